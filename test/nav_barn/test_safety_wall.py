"""The base's safety layer as a user meets it: hibre-sim, hibre-base and
hibre-sick as processes in lockstep, the Jackal 2.75 m from a wall, and a user
commanding full speed at it with `hibre call base SetVelocity`. With the
layer on, the robot slows, stops before contact and the drive still ends
DONE; with it off (the control case) the same call hits the wall, so the
scenario can fail."""
import json
import time
import os
import tempfile
import unittest

from hibre_proc import ModuleProcess, cli, cli_bg

# The Jackal's front is 0.254 m ahead of its centre; the wall's face at 2.95 m.
WORLD = """
name: safety_wall
robot:
  preset: jackal
  start: {x: 0, y: 0, theta: 0, pan: 0}
walls:
  - {from: [3, -3], to: [3, 3], thickness: 0.1, height: 1.0, gray: 200}
  - {from: [-3, -3], to: [-3, 3], thickness: 0.1, height: 1.0, gray: 200}
  - {from: [-3, 3], to: [3, 3], thickness: 0.1, height: 1.0, gray: 200}
  - {from: [-3, -3], to: [3, -3], thickness: 0.1, height: 1.0, gray: 200}
"""
FRONT = 0.254
WALL_FACE = 2.95
FULL_SPEED = 1.99  # m/s: the jackal's wheel_speed_max is 20.4 rad/s x 0.098 m


def output(r):
    assert r.returncode == 0, r.stdout + r.stderr
    return json.loads(r.stdout)["output"]


class WallAhead(unittest.TestCase):
    def run_at_the_wall(self, safety):
        with tempfile.TemporaryDirectory() as d:
            world = os.path.join(d, "safety_wall.yaml")
            with open(world, "w") as f:
                f.write(WORLD)
            params = json.dumps({"robot": "jackal", "safety": safety})
            base = ModuleProcess("hibre-base", "--clock", "sim", "--params", params)
            sick = ModuleProcess("hibre-sick", "--clock", "sim")
            sim = ModuleProcess("hibre-sim", "--world", world, "--clock", "sim", "--modules", "base,sick",
                                name="sim")
            mods = (base, sick, sim)
            try:
                for m in mods:
                    m.wait_ready()
                # Into a file, not a pipe: nothing reads a pipe until the end,
                # and once it is full the watcher blocks and misses the stop.
                watched = open(os.path.join(d, "safety.jsonl"), "w+")
                watch = cli_bg("watch", "HIBRE/base/safety", stdout=watched)
                r = cli("call", "base", "SetVelocity",
                        json.dumps({"v": FULL_SPEED, "w": 0.0, "pan_rate": 0.0, "duration_s": 3.0}),
                        "--timeout", "60")
                truth = output(cli("call", "sim", "GetTruth"))
                # The robot stays where it stopped and the base keeps posting
                # its state every period: give the watcher time to read the
                # last ones before it is ended (not a timing assertion).
                time.sleep(1.5)
                watch.terminate()
                watch.communicate(timeout=10)
                watched.seek(0)
                seen = [json.loads(line)["value"] for line in watched.read().splitlines()]
                watched.close()
                self.assertTrue(seen, "no safety poster seen")
                return r, truth, seen
            finally:
                codes = [m.stop() for m in mods]
                for m in mods:
                    m.proc.stdout.close()
                self.assertEqual(codes, [0, 0, 0])

    def test_full_speed_at_a_wall_stops_before_contact(self):
        r, truth, seen = self.run_at_the_wall(True)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)  # the drive ends DONE, at rest
        self.assertFalse(truth["collision"], truth)
        gap = WALL_FACE - (truth["x"] + FRONT)
        self.assertGreater(gap, 0.0)
        self.assertLess(gap, 0.25, "stopped, but far from the wall")
        self.assertGreater(truth["min_clearance"], 0.0)
        self.assertEqual(truth["v"], 0.0)
        # The poster says why: slowed in the zone, then stopped at the margin.
        states = [s["state"] for s in seen]
        self.assertIn("slowdown", states)
        self.assertIn("stop", states)
        self.assertTrue(all(s["enabled"] for s in seen))
        self.assertGreater(max(s["points"] for s in seen), 100)

    def test_without_the_layer_the_same_call_hits_the_wall(self):
        _, truth, seen = self.run_at_the_wall(False)
        self.assertFalse(any(s["enabled"] for s in seen))
        self.assertEqual({s["state"] for s in seen}, {"inactive"})
        self.assertTrue(truth["collision"] or truth["x"] + FRONT > WALL_FACE, truth)


if __name__ == "__main__":
    unittest.main()
