"""replay --verify and plot on a fresh fig05 run (sim, base, tracker, servo):
every module of the run reruns identically on its log; a log whose inputs
were altered fails at the right tick; the plots' data are the log's; a log
cut at a random byte is plotted up to the cut."""
import json
import os
import random
import re
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()

OUT = tempfile.mkdtemp(prefix="hibre-replay-fig05-")
LOG = os.path.join(OUT, "run.lcmlog")


def setUpModule():
    r = rc.run_mission("fig05", OUT)
    assert r.returncode == 0, r.stdout + r.stderr


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


class Verify(unittest.TestCase):
    def test_every_module_reruns_identically(self):
        for module in ("tracker", "servo", "base"):
            r = rc.hibre("replay", LOG, "--verify", module, "-q")
            self.assertEqual(r.returncode, 0, f"{module}: {r.stdout}{r.stderr}")
            self.assertIn(f"identical: {module} over", r.stdout)

    def test_altered_features_fail_at_the_first_tick_the_servo_used_them(self):
        bad = os.path.join(OUT, "altered-features", "run.lcmlog")
        os.makedirs(os.path.dirname(bad))
        shutil.copy(os.path.join(OUT, "mission.yaml"), os.path.dirname(bad))

        def shift(m):
            m.points[0].u += 3.0
            m.points[0].x += 3.0 / 600.0
        fed = rc.alter(LOG, bad, "HIBRE/tracker/features", 3000, shift)
        self.assertIsNotNone(fed)
        expected = rc.first_output_tick_from(bad, {"HIBRE/servo/command", "HIBRE/servo/servo"}, "servo", fed)
        r = rc.hibre("replay", bad, "--verify", "servo", "-q")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertRegex(r.stdout, rf"^differs: HIBRE/servo/\w+ at tick {expected}: ")
        # The tracker's own poster is what was altered: rerun on the untouched
        # frames, it differs from the log at the first altered message.
        r = rc.hibre("replay", bad, "--verify", "tracker", "-q")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertRegex(r.stdout, rf"^differs: HIBRE/tracker/features at tick {fed - 1}: points\[0\]\.u: ")

    def test_unknown_module_and_missing_mission_are_clear_errors(self):
        r = rc.hibre("replay", LOG, "--verify", "nosuch")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no module 'nosuch' to verify (the run's modules: base, tracker, servo)", r.stderr)
        alone = os.path.join(OUT, "alone")
        os.makedirs(alone)
        os.symlink(LOG, os.path.join(alone, "run.lcmlog"))
        r = rc.hibre("replay", os.path.join(alone, "run.lcmlog"), "--verify", "servo")
        self.assertEqual(r.returncode, 2)
        self.assertIn("mission.yaml: cannot read the run's mission", r.stderr)


class Plot(unittest.TestCase):
    def test_the_run_drew_its_figures_and_their_data_are_the_logs(self):
        plots = os.path.join(OUT, "plots")
        for name in ("path", "image", "gains", "speeds"):
            for ext in ("png", "svg"):
                self.assertGreater(os.path.getsize(os.path.join(plots, f"{name}.{ext}")), 1000)
        with open(os.path.join(plots, "figures.json")) as f:
            run = json.load(f)["runs"][0]
        types = rc.decoder()
        truth, tracks = [], {}
        for e in rc.events(LOG):
            if e.channel == "HIBRE_SIM/truth":
                m = types.decode(e.data)
                truth.append((m.x, m.y))
            elif e.channel == "HIBRE/tracker/features":
                m = types.decode(e.data)
                for i, p in enumerate(m.points):
                    if p.valid:
                        tracks.setdefault(str(i), []).append([p.u, p.v])
        self.assertGreater(len(truth), 7000)
        self.assertEqual(list(zip(run["path"]["x"], run["path"]["y"])), truth)
        self.assertEqual(sorted(tracks), ["0", "1", "2", "3"])
        self.assertEqual(run["feature_tracks"], tracks)
        self.assertEqual(run["desired_px"], [[260, 180], [380, 180], [380, 300], [260, 300]])
        self.assertFalse(run["damaged"])

    def test_a_log_cut_at_a_random_byte_is_plotted_up_to_the_cut(self):
        size = os.path.getsize(LOG)
        cut_at = random.Random(os.getpid()).randrange(size // 5, size - size // 5)
        cut_dir = os.path.join(OUT, "cut")
        os.makedirs(cut_dir)
        cut = os.path.join(cut_dir, "run.lcmlog")
        with open(LOG, "rb") as src, open(cut, "wb") as dst:
            dst.write(src.read(cut_at))
        r = rc.hibre("plot", cut, "--out", os.path.join(cut_dir, "plots"))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        m = re.search(r"byte (\d+) of (\d+): the log is cut inside an event", r.stderr)
        self.assertIsNotNone(m, f"cut at {cut_at}: {r.stderr}")
        self.assertEqual(int(m.group(2)), cut_at)
        with open(os.path.join(cut_dir, "plots", "figures.json")) as f:
            run = json.load(f)["runs"][0]
        types = rc.decoder()
        truth = [(m.x, m.y) for m in (types.decode(e.data) for e in rc.events(cut)
                                      if e.channel == "HIBRE_SIM/truth")]
        self.assertTrue(run["damaged"])
        self.assertEqual(list(zip(run["path"]["x"], run["path"]["y"])), truth)
        self.assertGreater(len(truth), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
