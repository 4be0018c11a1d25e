"""Issue 13: `hibre bench all --quick` runs every benchmark of the build that
writes JSON and the quick missions, and writes one table: each benchmark's
figures with their anchors, the missions' real-time factors, log bytes per
simulated second and every module's peak resident size."""
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import hibre_proc as hp  # noqa: E402

OUT = tempfile.mkdtemp(prefix="hibre-bench-all-")


def setUpModule():
    global RESULT
    RESULT = subprocess.run([os.path.join(hp.BIN, "hibre-cli"), "bench", "all", "--quick", "--out", OUT],
                            capture_output=True, text=True, timeout=900)


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


def with_json():
    """The benchmarks of the build whose --help offers --json (as bench all decides)."""
    names = []
    for exe in sorted(glob.glob(os.path.join(hp.BIN, "hibre-bench-*"))):
        name = os.path.basename(exe)[len("hibre-bench-"):]
        if name == "all":
            continue
        h = subprocess.run([exe, "--help"], capture_output=True, text=True)
        if "--json" in h.stdout + h.stderr:
            names.append(name)
    return names


class BenchAll(unittest.TestCase):
    def test_it_succeeds_with_progress_lines(self):
        self.assertEqual(RESULT.returncode, 0, RESULT.stderr)
        self.assertIn("bench all: mission [2/3] fig12", RESULT.stderr)
        self.assertIn("bench all: mission [3/3] fig14", RESULT.stderr)
        self.assertIn("| source | figure | value | unit | anchor | anchor is | ratio | target |", RESULT.stdout)

    def test_every_benchmark_with_json_and_the_system_are_sections(self):
        with open(os.path.join(OUT, "bench-all.json")) as f:
            combined = json.load(f)
        sources = [s["source"] for s in combined["sections"]]
        self.assertEqual(sources, with_json() + ["system"])
        for s in combined["sections"]:
            self.assertTrue(s["figures"], s["source"])
        runtime = next(s for s in combined["sections"] if s["source"] == "runtime")
        rt = next(f for f in runtime["figures"] if f["name"] == "function request round trip p50")
        self.assertIn("anchor", rt)
        self.assertAlmostEqual(rt["ratio"], rt["value"] / rt["anchor"]["value"], places=6)
        with open(os.path.join(OUT, "bench-all.md")) as f:
            md = f.read()
        self.assertEqual(md.count("\n| runtime |"), len(runtime["figures"]))

    def test_the_system_rows_come_from_the_runs_summaries(self):
        with open(os.path.join(OUT, "bench-all.json")) as f:
            system = json.load(f)["sections"][-1]["figures"]
        by_name = {f["name"]: f for f in system}
        for m in ("fig05", "fig12"):
            with open(os.path.join(OUT, "runs", m, "summary.json")) as f:
                s = json.load(f)
            self.assertTrue(s["success"], m)
            self.assertEqual(by_name[f"{m}: real-time factor, lockstep"]["value"], s["real_time_factor"])
            self.assertEqual(by_name[f"{m}: log bytes per simulated second"]["value"], s["log"]["bytes_per_sim_s"])
            for mod in s["modules"]:
                row = by_name[f"{m}: peak resident size of {mod['name']}"]
                self.assertEqual(row["value"], mod["peak_rss_mb"])
                self.assertEqual(row["target"], "< 30")


if __name__ == "__main__":
    unittest.main()
