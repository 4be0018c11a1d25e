"""replay --verify on a fresh fig14 run: the servo (FollowWall, TurnCorner,
GotoObject and the blend) reruns identically on what the log says it
received, so a fig14 run is a regression test of it; and `./hibre plot`
draws its figures. (avoid and pancomp verify identically too, by hand: each
rerun takes as long as the run.)"""
import json
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "replay"))
import replay_common as rc  # noqa: E402

rc.in_venv()

OUT = tempfile.mkdtemp(prefix="hibre-replay-fig14-")
LOG = os.path.join(OUT, "run.lcmlog")


def setUpModule():
    r = rc.hibre("run", "fig14", "--out", OUT, "--no-plot", "--no-progress", "--dead-after", "5")
    assert r.returncode == 0, r.stdout + r.stderr


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


class Fig14Replay(unittest.TestCase):
    def test_the_servo_reruns_identically(self):
        r = rc.hibre("replay", LOG, "--verify", "servo", "-q")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("identical: servo over", r.stdout)
        self.assertIn("HIBRE/servo/wall", r.stdout)

    def test_plots(self):
        with tempfile.TemporaryDirectory() as plots:
            r = rc.hibre("plot", LOG, "--out", plots)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertTrue(os.path.exists(os.path.join(plots, "figures.json")))
            # The line tasks' figure: the wall's distance as the servo saw it.
            self.assertTrue(os.path.exists(os.path.join(plots, "wall.png")))
            with open(os.path.join(plots, "figures.json")) as f:
                wall = json.load(f)["runs"][0]["wall"]
            follow = [d for d, t in zip(wall["distance_m"], wall["task"]) if t == "FollowWall"]
            self.assertGreater(len(follow), 100)
            self.assertIn("TurnCorner", wall["task"])
            # The path figure marks where each servo task began: Fig. 14's sequence.
            with open(os.path.join(plots, "figures.json")) as f:
                starts = json.load(f)["runs"][0]["task_starts"]
            self.assertEqual([s["task"] for s in starts], ["FollowWall", "TurnCorner", "FollowWall", "GotoObject"])
            self.assertEqual([s["t"] for s in starts], sorted(s["t"] for s in starts))


if __name__ == "__main__":
    unittest.main(verbosity=2)
