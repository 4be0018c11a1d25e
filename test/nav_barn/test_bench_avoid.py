"""`hibre bench avoid` as a user runs it (here inside the test's own network
namespace): it starts hibre-sick, hibre-avoid and hibre-base, chains sweeps
to motor commands and writes its figures as JSON the way bench/report does.
Nothing here is timed: the test checks that every figure is there, finite and
positive, that sweeps were chained, and that raw LCM's hop is the anchor."""
import json
import math
import os
import subprocess
import tempfile
import unittest

from hibre_proc import BIN


class BenchAvoid(unittest.TestCase):
    def test_figures_as_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "avoid.json")
            p = subprocess.run([os.path.join(BIN, "hibre-bench-avoid"), "--scans", "40", "--json", out],
                               capture_output=True, text=True, timeout=280)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            with open(out) as f:
                doc = json.load(f)
        self.assertEqual(doc["benchmark"], "avoid")
        figures = {f["name"]: f for f in doc["figures"]}
        for name in ["avoid step per 361-beam scan, median", "avoid step per 361-beam scan, p99",
                     "sweep to motor command, p50", "sweep to motor command, p99"]:
            self.assertIn(name, figures)
            self.assertTrue(math.isfinite(figures[name]["value"]) and figures[name]["value"] > 0, name)
        for name in ["sweep to motor command, p50", "sweep to motor command, p99"]:
            self.assertEqual(figures[name]["anchor"]["name"], "raw LCM one hop")
            self.assertGreater(figures[name]["anchor"]["value"], 0)
        # A sweep's motor command comes after the sweep and after raw LCM's one hop.
        p50 = figures["sweep to motor command, p50"]
        self.assertGreater(p50["value"], p50["anchor"]["value"])
        # Most sweeps are chained; on a loaded machine a module that wakes late
        # steps once for two sweeps (one step for a burst), so not all are.
        self.assertGreaterEqual(figures["sweeps measured (chained to a motor command)"]["value"], 20)


if __name__ == "__main__":
    unittest.main(verbosity=2)
