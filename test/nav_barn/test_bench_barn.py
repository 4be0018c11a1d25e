"""`hibre bench barn` as a user runs it. On a grid file of its own: two
worlds (an open one, where the straight drive reaches the goal, and one with a
row of cylinders across the way, where the base's safety layer stops it
short: a timeout, no collision), each trial a real `hibre run` of the
barn-straight mission; then the same as two shards and their merge, which
must give the same barn.json figures. On BARN's own file, two worlds of the
default mission (go-to-goal with avoid). Bad input is refused with exit 2."""
import json
import os
import subprocess
import tempfile
import unittest

from hibre_proc import BIN

OPEN = ["1" * 30] + ["0" * 30] * 28 + ["1" * 30]
# Column 10 (y = 6.675 m) full across: no way through.
BLOCKED = [OPEN[0]] + ["0" * 10 + "1" + "0" * 19] * 28 + [OPEN[-1]]


def bench(*args):
    return subprocess.run([os.path.join(BIN, "hibre-bench-barn"), *args], capture_output=True, text=True,
                          timeout=600)


class BenchBarn(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.grids = os.path.join(cls.tmp.name, "two.txt")
        with open(cls.grids, "w") as f:
            for i, rows in enumerate((OPEN, BLOCKED)):
                f.write(f"# world {i}\n" + "\n".join(rows) + "\n")

    def run_ok(self, *args):
        r = bench("--grids", self.grids, "--mission", "barn-straight", *args)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return r

    def test_whole_then_shards_and_merge(self):
        out = os.path.join(self.tmp.name, "whole")
        r = self.run_ok("--out", out)
        self.assertIn("[2/2]", r.stderr)  # the progress lines
        whole = json.load(open(os.path.join(out, "barn.json")))
        for key in ("success_rate", "collision_rate", "timeout_rate", "score", "worlds"):
            self.assertIn(key, whole)
        by_world = {w["world"]: w for w in whole["worlds"]}
        self.assertEqual(by_world[0]["outcome"], "success")
        self.assertGreater(by_world[0]["score"], 0)
        self.assertGreater(by_world[0]["path_length"], 8.0)  # start to within 1 m of the goal
        self.assertEqual(by_world[1]["outcome"], "timeout")  # stopped, not crashed
        self.assertEqual(whole["collision_rate"], 0.0)
        self.assertEqual(whole["success_rate"], 0.5)
        summary = json.load(open(os.path.join(by_world[1]["run_dir"], "summary.json")))
        self.assertEqual(summary["collisions"], 0)
        self.assertGreater(summary["min_clearance_m"], 0.0)

        parts = []
        for k in (1, 2):
            d = os.path.join(self.tmp.name, f"part{k}")
            self.run_ok("--shard", f"{k}/2", "--out", d)
            parts.append(os.path.join(d, "barn.json"))
            self.assertEqual(len(json.load(open(parts[-1]))["worlds"]), 1)
        merged_dir = os.path.join(self.tmp.name, "merged")
        r = bench("merge", merged_dir, *parts)
        self.assertEqual(r.returncode, 0, r.stderr)
        merged = json.load(open(os.path.join(merged_dir, "barn.json")))
        for key in ("success_rate", "collision_rate", "timeout_rate", "score"):
            self.assertEqual(merged[key], whole[key], key)
        # The lockstep runs repeat: each trial's figures are the whole run's.
        self.assertEqual([(w["outcome"], w["time"], w["path_length"]) for w in merged["worlds"]],
                         [(w["outcome"], w["time"], w["path_length"]) for w in whole["worlds"]])

    def test_barns_own_worlds_with_go_to_goal(self):
        out = os.path.join(self.tmp.name, "barn")
        r = bench("--worlds", "0,6", "--out", out)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        j = json.load(open(os.path.join(out, "barn.json")))
        self.assertEqual(j["mission"], "barn")
        self.assertEqual([(w["world"], w["trial"]) for w in j["worlds"]], [(0, 0), (6, 0)])
        for w in j["worlds"]:
            self.assertIn(w["outcome"], ("success", "collision", "timeout"), w)
            summary = json.load(open(os.path.join(w["run_dir"], "summary.json")))
            self.assertEqual(summary["world"].endswith(f"barn_{w['world']}.yaml"), True, summary["world"])
            # The judge's path is the truth's up to the outcome: never more than the run's.
            self.assertLessEqual(w["path_length"], summary["path_length_m"] + 0.05)
            self.assertGreaterEqual(w["reference_length"], 9.99)  # our A*: no shorter than the 10 m line
        rates = j["success_rate"] + j["collision_rate"] + j["timeout_rate"]
        self.assertAlmostEqual(rates, 1.0)

    def test_bad_input_is_refused_with_the_file_and_line(self):
        bad = os.path.join(self.tmp.name, "bad.txt")
        with open(bad, "w") as f:
            f.write("# world 0\n" + "\n".join(OPEN[:5]) + "\n01x\n")
        r = bench("--grids", bad)
        self.assertEqual(r.returncode, 2)
        self.assertIn("bad.txt:", r.stderr)
        r = bench("--grids", self.grids, "--worlds", "5")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--worlds", r.stderr)
        r = bench("--grids", self.grids, "--shard", "3/2")
        self.assertEqual(r.returncode, 2)
        r = bench("merge", os.path.join(self.tmp.name, "m"), self.grids)
        self.assertEqual(r.returncode, 2)
        self.assertIn("two.txt", r.stderr)


if __name__ == "__main__":
    unittest.main()
