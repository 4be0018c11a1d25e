"""hibre-sim refuses bad input before it starts anything: a bad world file
(file:line: what), a bad parameter, a missing --world; each is exit code 2
with one clear line. Its --interface needs no world."""
import json
import os
import subprocess
import tempfile
import unittest

from hibre_proc import BIN

SIM = os.path.join(BIN, "hibre-sim")
ROOM = os.path.join(os.environ.get("HIBRE_SOURCE_DIR", ".."), "sim", "worlds", "empty_room.yaml")
ROBOT = "robot:\n  preset: hibre2bis\n  start: {x: 0, y: 0}\n"


def run_sim(*args):
    return subprocess.run([SIM, "--lcm-url", "memq://", "--duration", "0.01", *args],
                          capture_output=True, text=True, timeout=60)


class BadInputIsRefused(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def world(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def refused(self, args, says):
        r = run_sim(*args)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(says, r.stderr)
        self.assertNotIn("running as", r.stderr)  # refused before the module runs

    def test_bad_worlds(self):
        cases = [
            ("nan.yaml", "robot:\n  preset: hibre2bis\n  start: {x: .nan, y: 0}\n", ":3:14: robot.start.x: must be finite"),
            ("empty.yaml", "", ":1: is empty"),
            ("wall.yaml", ROBOT + "walls:\n  - {from: [-1, 0], to: [1, 0], thickness: 0.2}\n",
             ":3:10: robot.start: puts the robot's footprint in collision with walls[0]"),
            ("preset.yaml", "robot:\n  preset: nobody\n  start: {x: 0, y: 0}\n", ":2:11: robot.preset: names no usable"),
            ("target.yaml", ROBOT + "targets:\n  - {centre: [3, 0, 1], yaw: 0, width: 0}\n",
             ":5:40: targets[0].width: must be > 0"),
            ("point.yaml", ROBOT + "walls:\n  - {from: [2, 1], to: [2, 1]}\n", ":5:24: walls[0].to: must differ"),
        ]
        for name, text, says in cases:
            with self.subTest(name):
                path = self.world(name, text)
                self.refused(["--world", path], path + says)

    def test_a_huge_file_is_refused_unread(self):
        path = os.path.join(self.dir.name, "huge.yaml")
        with open(path, "w") as f:
            f.write(ROBOT + "circles:\n")
            line = "  - {centre: [100, 100], radius: 0.1}\n"
            f.write(line * (20_000_000 // len(line)))
        self.refused(["--world", path], path + ": is 20 MB: a world file may have at most 1 MB")

    def test_bad_parameters_and_options(self):
        self.refused(["--world", ROOM, "--param", "seed=-1"], "parameter 'seed': must be in [0")
        self.refused(["--world", ROOM, "--param", "motor_timeout_s=0"], "'motor_timeout_s'")
        self.refused([], "--world is required")

    def test_a_good_world_runs_and_the_interface_needs_none(self):
        r = run_sim("--world", ROOM, "--clock", "wall")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("ended at t=0.010 s", r.stderr)
        r = subprocess.run([SIM, "--interface"], capture_output=True, text=True, timeout=30)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["module"], "sim")


if __name__ == "__main__":
    unittest.main(verbosity=2)
