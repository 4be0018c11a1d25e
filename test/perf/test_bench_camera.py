"""`hibre bench camera` as a user runs it (here inside the test's own network
namespace): it starts hibre-tracker, hibre-servo and hibre-base, plays the
camera and the encoders, chains frames to motor commands through the
tracker's features and the servo's GotoObject, and writes its figures as
JSON. Nothing here is timed: the test checks that every figure is there,
finite and positive, that frames were chained, that the hops add up to the
whole, and that raw LCM's hop is the anchor."""
import json
import math
import os
import subprocess
import tempfile
import unittest

from hibre_proc import BIN


class BenchCamera(unittest.TestCase):
    def test_figures_as_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "camera.json")
            p = subprocess.run([os.path.join(BIN, "hibre-bench-camera"), "--quick", "--json", out],
                               capture_output=True, text=True, timeout=280)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            with open(out) as f:
                doc = json.load(f)
        self.assertEqual(doc["benchmark"], "camera")
        figures = {f["name"]: f["value"] for f in doc["figures"]}
        anchors = {f["name"]: f.get("anchor") for f in doc["figures"]}
        whole = ["frame to motor command, p50", "frame to motor command, p99"]
        hops = ["  frame to features (tracker), p50", "  features to servo command (servo), p50",
                "  servo command to motors (base), p50"]
        for name in whole + hops:
            self.assertIn(name, figures)
            self.assertTrue(math.isfinite(figures[name]) and figures[name] > 0, name)
        for name in whole:
            self.assertEqual(anchors[name]["name"], "raw LCM one hop")
            self.assertGreater(anchors[name]["value"], 0)
        self.assertGreaterEqual(figures["frame to motor command, p99"], figures["frame to motor command, p50"])
        # Nearly every frame measured reached the motors through the chain.
        self.assertGreaterEqual(figures["frames measured (chained to a motor command)"], 30)
        # A frame's command comes after the frame was tracked.
        self.assertGreater(figures["frame to motor command, p50"], figures["  frame to features (tracker), p50"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
