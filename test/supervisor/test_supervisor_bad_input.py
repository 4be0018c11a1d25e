"""Bad input refused before anything starts, with exit 2 and the line
(issue 9): billion-laughs blocks in a mission, command lines too long for
the kernel, worlds the simulator would refuse, desired points that do not
match the tracker, NUL bytes in messages, an empty --out."""
import os
import re
import subprocess
import unittest

from supervisor_proc import SUPERVISOR, WORLD, env, run, summary
from test_supervisor_failures import GOOD, Tmp


def laughs(indent, levels=9):
    """A YAML block whose last key expands to 10^levels strings."""
    pad = " " * indent
    lines = [f"{pad}l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, levels):
        lines.append(f"{pad}l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]")
    return "\n".join(lines)


def check(*args):
    p = subprocess.run([SUPERVISOR, "check", *args], capture_output=True, text=True, env=env(),
                       timeout=120)
    return p.returncode, p.stderr + p.stdout


class ExpandingMissions(Tmp):
    def test_a_billion_laughs_in_args_is_refused_at_its_line(self):
        text = GOOD.replace("    args: {v: 0.25, w: 0.0, duration_s: 0.5}\n",
                            "    args:\n" + laughs(6) + "\n")
        mission = self.write("m.yaml", text)
        out = self.path("out")
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 2, err)
        self.assertRegex(err, re.escape(mission) + r":19:7: tasks\[0\]\.args\.l4\[.*\]: the document "
                         r"expands to more than 100000 nodes")
        self.assertFalse(os.path.exists(out))

    def test_a_billion_laughs_in_parameters_is_refused_at_its_line(self):
        text = GOOD.replace("    parameters: {max_pan_rate: 1.0}\n",
                            "    parameters:\n" + laughs(6) + "\n")
        code, err = check(self.write("m.yaml", text))
        self.assertEqual(code, 2, err)
        self.assertIn("the document expands to more than 100000 nodes", err)
        self.assertNotIn("is it a hibre module", err)

    def test_parameters_too_long_for_a_command_line_are_reported_as_such(self):
        # 300 kB of parameters: within the bounds, but over the kernel's 128 kB
        # per argument of a command line (--params JSON).
        text = GOOD.replace("    parameters: {max_pan_rate: 1.0}\n",
                            "    parameters: {notes: " + "x" * 300000 + "}\n")
        code, err = check(self.write("m.yaml", text))
        self.assertEqual(code, 2, err)
        self.assertIn("its command line is too long", err)
        self.assertNotIn("is it a hibre module", err)
        self.assertNotIn("exited with code 127", err)


ROBOT = "robot:\n  preset: hibre2bis\n  start: {x: 0, y: 0, theta: 0}\n"
TARGET = ("targets:\n  - {centre: [3, 0, 1.0], yaw: 3.14159, width: 0.4, height: 0.4, gray: 240,"
          " dots: {spacing: 0.2, radius: 0.02, gray: 20}}\n")

# (what, the world's text (None: a 100 MB file), words in the message). The
# messages are sim/world's loader's (world::load_world), file:line.
BAD_WORLDS = [
    ("NaN pose", "robot:\n  preset: hibre2bis\n  start: {x: .nan, y: 0}\n", "start.x"),
    ("NaN pose, plain nan", "robot:\n  preset: hibre2bis\n  start: {x: nan, y: 0}\n", "start.x"),
    ("robot inside a wall", ROBOT + "walls:\n  - {from: [-1, 0], to: [1, 0], thickness: 0.2,"
     " height: 1.0, gray: 200}\n", "in collision"),
    ("missing preset", "robot:\n  preset: nosuch\n  start: {x: 0, y: 0}\n", "nosuch"),
    ("zero-size target", ROBOT + TARGET.replace("width: 0.4", "width: 0"), "width"),
    ("zero-size dots", ROBOT + TARGET.replace("radius: 0.02", "radius: 0"), "radius"),
    ("wall with from == to", ROBOT + "walls:\n  - {from: [2, 2], to: [2, 2], thickness: 0.1,"
     " height: 1.0, gray: 200}\n", "from"),
    ("empty file", "", "w.yaml"),
    # The bound of every strict YAML file (8 MiB), or the loader's own for
    # worlds (1 MB) where it has one: either refuses it unread.
    ("100 MB file", None, ("is larger than", "MB: a world file may have at most")),
]


def GOOD_MISSION(t):
    return t.write("good.yaml", GOOD)


class BadWorlds(Tmp):
    def world(self, text):
        path = self.path("w.yaml")
        if text is None:
            with open(path, "wb") as f:
                f.write(b"# a world\n")
                f.truncate(100 << 20)  # sparse: 100 MB to read, none to write
        else:
            self.write("w.yaml", text)
        return path

    def test_each_is_refused_with_exit_2_before_any_process_starts(self):
        for what, text, words in BAD_WORLDS:
            with self.subTest(what):
                world = self.world(text)
                out = self.path("out")
                code, err = run(GOOD_MISSION(self), "--world", world, "--out", out)
                self.assertEqual(code, 2, err)
                self.assertIn(world, err)
                alternatives = words if isinstance(words, tuple) else (words,)
                self.assertTrue(any(w in err for w in alternatives), err)
                self.assertNotIn("started", err)
                self.assertFalse(os.path.exists(out), "no run folder for a refused world")
                code, err = check(GOOD_MISSION(self), "--world", world)
                self.assertEqual(code, 2, err)

    def test_a_mission_naming_a_bad_world_is_refused_too(self):
        world = self.world(BAD_WORLDS[2][1])
        code, err = check(self.write("m.yaml", GOOD.replace(f"world: {WORLD}", f"world: {world}")))
        self.assertEqual(code, 2, err)
        self.assertIn("in collision", err)


VS = """world: vs_fig02
clock: sim
timeout_s: 60
modules:
  - {name: sim, binary: hibre-sim}
  - {name: base, binary: hibre-base}
  - {name: tracker, binary: hibre-tracker}
  - {name: servo, binary: hibre-servo}
tasks:
  - name: track
    module: tracker
    service: Track
    args: {n_dots: 4, threshold: 0, timeout_s: 2.0}
    timeout_s: 3
  - name: go
    module: servo
    service: GotoObject
    args:
      s_star_px: POINTS
      z_star: 1.0
      tolerance_px: 2.0
      timeout_s: 50
    timeout_s: 55
"""


class SmallerOnes(Tmp):
    def test_desired_points_must_match_the_tracked_dots(self):
        square = "[[260, 180], [380, 180], [380, 300], [260, 300]]"
        self.assertEqual(check(self.write("ok.yaml", VS.replace("POINTS", square)))[0], 0)
        for what, points in [("none", "[]"), ("3", "[[260, 180], [380, 180], [380, 300]]"),
                             ("5", square[:-1] + ", [1, 2]]"),
                             ("10000", "[" + ", ".join(["[1, 2]"] * 10000) + "]")]:
            with self.subTest(what):
                code, err = check(self.write("m.yaml", VS.replace("POINTS", points)))
                self.assertEqual(code, 2, err)
                self.assertIn("tasks[1].args.s_star_px: bad argument", err)

    def test_a_nul_byte_in_a_value_is_printed_escaped(self):
        text = GOOD.replace("  - name: side\n", '  - name: "track\\0er"\n')
        code, err = check(self.write("m.yaml", text))
        self.assertEqual(code, 2, err)
        self.assertIn("'track\\x00er'", err)

    def test_an_empty_out_is_refused(self):
        code, err = run(self.write("good.yaml", GOOD), "--out", "")
        self.assertEqual(code, 2, err)
        self.assertIn("--out", err)
        self.assertNotIn("started", err)

    def test_a_world_without_obstacles_has_no_clearance(self):
        world = self.write("open.yaml", ROBOT)
        out = self.path("out")
        code, err = run(self.write("good.yaml", GOOD), "--world", world, "--out", out)
        self.assertEqual(code, 0, err)
        self.assertIsNone(summary(out)["min_clearance_m"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
