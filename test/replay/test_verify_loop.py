"""replay --verify on a fresh fig12 run, the whole loop as processes (sim,
base, sick, tracker, avoid, pancomp, servo): the modules that came with
obstacle avoidance rerun identically on their log too."""
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()

OUT = tempfile.mkdtemp(prefix="hibre-replay-fig12-")
LOG = os.path.join(OUT, "run.lcmlog")


def setUpModule():
    r = rc.run_mission("fig12", OUT)
    assert r.returncode == 0, r.stdout + r.stderr


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


class VerifyLoop(unittest.TestCase):
    def test_avoid_pancomp_and_servo_rerun_identically(self):
        for module in ("avoid", "pancomp", "servo"):
            r = rc.hibre("replay", LOG, "--verify", module, "-q")
            self.assertEqual(r.returncode, 0, f"{module}: {r.stdout}{r.stderr}")
            self.assertIn(f"identical: {module} over", r.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
