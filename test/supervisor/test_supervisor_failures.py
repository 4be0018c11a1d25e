"""The supervisor when things go wrong: malformed missions (exit 2 with the
line, nothing started), modules killed or hung mid-mission (module_failed or
a restart, as the mission says), Ctrl-C and SIGTERM (the mission aborted,
the robot stopped, the log complete, no process left)."""
import os
import re
import signal
import tempfile
import time
import unittest

import lcmlog
from supervisor_proc import (WORLD, Run, processes_of_run, run, square_mission, summary,
                             wait_gone)


class Tmp(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="hibre-supervisor-")
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp, name)

    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def assert_nothing_left(self, out):
        s = summary(out)
        pids = [p for m in s["modules"] for p in m["pids"]]
        self.assertEqual(wait_gone(pids), [], s["modules"])
        self.assertEqual(processes_of_run(out), [])

    def assert_log_complete(self, out):
        # Readable to its very end (no torn last event), and it has the
        # modules' last status posters, published as they stopped.
        events = lcmlog.read_events(os.path.join(out, "run.lcmlog"))
        self.assertEqual(summary(out)["log"]["events"], len(events))
        return events


GOOD = f"""world: {WORLD}
clock: sim
timeout_s: 60
modules:
  - name: sim
    binary: hibre-sim
  - name: base
    binary: hibre-base
    parameters: {{max_pan_rate: 1.0}}
tasks:
  - name: side
    module: base
    service: SetVelocity
    args: {{v: 0.25, w: 0.0, duration_s: 0.5}}
    timeout_s: 6
"""


class MalformedMissions(Tmp):
    CASES = [
        # (what, replace this, with this, line, words in the message)
        ("YAML syntax", "tasks:\n", "tasks: [\n", 11, "YAML syntax error"),
        ("unknown key", "timeout_s: 60", "timout_s: 60", 3, "unknown key 'timout_s'"),
        ("unknown module", "module: base", "module: bsae", 12, "did you mean 'base'"),
        ("unknown service", "service: SetVelocity", "service: SetVelocty", 11,
         "has no service 'SetVelocty'; did you mean 'SetVelocity'"),
        ("unknown argument", "v: 0.25,", "vv: 0.25,", 11, "vv"),
        ("argument of the wrong type", "v: 0.25,", "v: fast,", 11, "base_velocity_t"),
        ("unknown parameter", "max_pan_rate: 1.0", "max_pan_rat: 1.0", 7,
         "has no parameter 'max_pan_rat'; did you mean 'max_pan_rate'"),
        ("missing binary", "binary: hibre-base", "binary: hibre-bas", 7, "not found in"),
        ("negative timeout", "timeout_s: 6\n", "timeout_s: -6\n", 15, "must be > 0"),
    ]

    def test_each_is_refused_with_its_line_and_nothing_starts(self):
        for what, old, new, line, words in self.CASES:
            with self.subTest(what):
                self.assertIn(old, GOOD)
                mission = self.write("bad.yaml", GOOD.replace(old, new, 1))
                out = self.path("out")
                code, err = run(mission, "--out", out)
                self.assertEqual(code, 2, err)
                self.assertRegex(err, re.escape(mission) + f":{line}:\\d+: ")
                self.assertIn(words, err)
                self.assertNotIn("started", err)
                self.assertFalse(os.path.exists(out), "no run folder for a refused mission")

    def test_the_good_mission_runs(self):
        out = self.path("out")
        code, err = run(self.write("good.yaml", GOOD), "--out", out)
        self.assertEqual(code, 0, err)
        self.assertEqual(summary(out)["outcome"], "reached")

    def test_a_missing_mission_lists_the_available_ones(self):
        code, err = run("drive-sqaure")
        self.assertEqual(code, 2)
        self.assertIn("drive-square", err)

    def test_a_module_refusing_its_parameters_at_start_is_bad_input(self):
        mission = self.write("m.yaml", f"""world: {WORLD}
clock: wall
timeout_s: 10
modules:
  - name: example
    binary: hibre-example
    parameters: {{speed_limit: -1}}
tasks:
  - {{module: example, service: Wait, args: {{duration_s: 0.1}}, timeout_s: 2}}
""")
        out = self.path("out")
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 2, err)
        self.assertIn("while starting", err)
        self.assertIn("speed_limit", err)  # the module's own message, from its log
        self.assertEqual(summary(out)["outcome"], "module_failed")
        self.assert_nothing_left(out)


class KilledModules(Tmp):
    def test_a_module_that_is_not_restarted_fails_the_mission(self):
        mission = square_mission(self.path("m.yaml"), sides=3)
        out = self.path("out")
        r = Run(mission, "--out", out)
        base = r.pid_of("base")
        r.wait_line("task turn-1:")
        os.kill(base, signal.SIGKILL)
        self.assertEqual(r.wait(), 1, r.text())
        self.assertIn(f"base (pid {base}) killed by signal 9 (SIGKILL); not restarted", r.text())
        s = summary(out)
        self.assertEqual(s["outcome"], "module_failed")
        self.assertFalse(s["success"])
        outcomes = [t["outcome"] for t in s["tasks"]]
        self.assertIn("module_failed", outcomes)
        self.assertEqual(outcomes[outcomes.index("module_failed") + 1:],
                         ["not_run"] * (len(outcomes) - outcomes.index("module_failed") - 1))
        self.assert_log_complete(out)
        self.assert_nothing_left(out)

    def test_a_restarted_module_makes_its_task_resend_its_request(self):
        mission = square_mission(self.path("m.yaml"), sides=2,
                                 base_restart="{when: on_failure, max_restarts: 2, initial_delay_s: 0.2}")
        out = self.path("out")
        r = Run(mission, "--out", out)
        base = r.pid_of("base")
        r.wait_line("task side-2:")
        os.kill(base, signal.SIGKILL)
        self.assertEqual(r.wait(), 0, r.text())
        s = summary(out)
        self.assertEqual(s["outcome"], "reached")
        tasks = {t["name"]: t for t in s["tasks"]}
        self.assertEqual([t["outcome"] for t in s["tasks"]], ["done"] * 4)
        self.assertEqual(tasks["side-2"]["attempts"], 2, "resent to the restarted base")
        self.assertEqual(tasks["turn-2"]["attempts"], 1)
        mod = {m["name"]: m for m in s["modules"]}
        self.assertEqual(mod["base"]["restarts"], 1)
        self.assertEqual(len(mod["base"]["pids"]), 2)
        self.assertEqual(mod["base"]["pids"][0], base)
        self.assertIn("base restarted (restart 1)", r.text())
        # Each process of the base numbers its posters from 1, without a gap.
        events = self.assert_log_complete(out)
        seq = [lcmlog.poster_sequence(e.data) for e in events if e.channel == "HIBRE/base/odometry"]
        restarts = [i for i in range(1, len(seq)) if seq[i] == 1]
        self.assertEqual(len(restarts), 1)
        k = restarts[0]
        self.assertEqual(seq[:k], list(range(1, k + 1)))
        self.assertEqual(seq[k:], list(range(1, len(seq) - k + 1)))
        self.assert_nothing_left(out)

    def test_a_module_the_tasks_do_not_use_restarts_and_the_mission_goes_on(self):
        # drive-square as shipped: the laser driver restarts on failure.
        out = self.path("out")
        r = Run("drive-square", "--out", out)
        sick = r.pid_of("sick")
        r.wait_line("task side-2:")
        os.kill(sick, signal.SIGKILL)
        self.assertEqual(r.wait(), 0, r.text())
        s = summary(out)
        self.assertEqual(s["outcome"], "reached")
        self.assertTrue(s["success"], s["failed_criteria"])
        mod = {m["name"]: m for m in s["modules"]}
        self.assertEqual(mod["sick"]["restarts"], 1)
        self.assertEqual(mod["base"]["restarts"], 0)
        self.assertEqual([t["attempts"] for t in s["tasks"]], [1] * 8)
        self.assert_nothing_left(out)

    def test_a_hung_module_is_declared_dead_within_half_a_second(self):
        out = self.path("out")
        r = Run("drive-square", "--out", out)
        sick = r.pid_of("sick")
        r.wait_line("task side-2:")
        os.kill(sick, signal.SIGSTOP)  # alive, but silent
        line = r.wait_line("published no status for")
        silent = float(re.search(r"no status for ([0-9.]+) s", line).group(1))
        self.assertGreaterEqual(silent, 0.5)
        self.assertLess(silent, 1.0, "the limit is 0.5 s; checked every few milliseconds")
        self.assertIn(f"SIGKILL sent to pid {sick}", line)
        self.assertEqual(r.wait(), 0, r.text())
        s = summary(out)
        self.assertEqual(s["outcome"], "reached")
        self.assertEqual({m["name"]: m["restarts"] for m in s["modules"]}["sick"], 1)
        print(f"\nhung sick: declared dead after {silent} s of silence")
        self.assert_nothing_left(out)


class Collisions(Tmp):
    def test_a_collision_ends_the_run(self):
        # Straight at the +x wall: the robot starts at x = -2.5 m, facing it.
        mission = self.write("m.yaml", f"""world: {WORLD}
timeout_s: 60
modules:
  - {{name: sim, binary: hibre-sim}}
  - {{name: base, binary: hibre-base}}
tasks:
  - {{name: ahead, module: base, service: SetVelocity, args: {{v: 0.5, duration_s: 30}}, timeout_s: 35}}
  - {{name: never, module: base, service: Stop, timeout_s: 1}}
""")
        out = self.path("out")
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 1, err)
        s = summary(out)
        self.assertEqual(s["outcome"], "collision")
        self.assertEqual(s["collisions"], 1)
        self.assertEqual(s["min_clearance_m"], 0.0)
        self.assertEqual([t["outcome"] for t in s["tasks"]], ["collision", "not_run"])
        # The wall's face is at x = 3.95 m; the robot's front reaches it after
        # about 6 m at 0.5 m/s (plus the base's acceleration).
        self.assertAlmostEqual(s["path_length_m"], 6.1, delta=0.3)
        self.assertAlmostEqual(s["first_collision"]["sim_time_s"], 12.4, delta=0.6)
        self.assertLess(s["sim_time_s"] - s["first_collision"]["sim_time_s"], 0.02,
                        "the run ends at the tick of the collision")
        self.assertIn("stopping the robot: base.Stop", err)
        self.assert_nothing_left(out)


class Signals(Tmp):
    def test_ctrl_c_aborts_stops_the_robot_and_leaves_a_complete_log(self):
        out = self.path("out")
        r = Run("drive-square", "--out", out)
        base = r.pid_of("base")
        r.wait_line("task side-2:")
        r.signal(signal.SIGINT)
        self.assertEqual(r.wait(), 1, r.text())
        self.assertIn("stopping the robot: base.Stop", r.text())
        self.assertIn("stopping the robot: base.Disable", r.text())
        s = summary(out)
        self.assertEqual(s["outcome"], "aborted")
        self.assertFalse(s["success"])
        self.assertGreater(s["sim_time_s"], 4.0)
        events = self.assert_log_complete(out)
        # The stop requests and their replies, and the modules' last status.
        services = [lcmlog.request_header(e.data)[2] for e in events
                    if e.channel == "HIBRE/base/request"]
        self.assertEqual(services[-2:], ["Stop", "Disable"])
        last = {}
        for e in events:
            if e.channel.endswith("/status"):
                last[e.channel] = e
        self.assertEqual(set(last), {"HIBRE/sim/status", "HIBRE/base/status", "HIBRE/sick/status"})
        self.assertIn(base, [p for m in s["modules"] for p in m["pids"]])
        self.assert_nothing_left(out)

    def test_sigterm_aborts_a_wall_clock_mission(self):
        mission = self.write("m.yaml", f"""world: {WORLD}
clock: wall
timeout_s: 60
modules:
  - name: example
    binary: hibre-example
tasks:
  - {{name: long, module: example, service: Wait, args: {{duration_s: 30}}, timeout_s: 40}}
""")
        out = self.path("out")
        r = Run(mission, "--out", out)
        r.wait_line("task long:")
        time.sleep(0.3)
        r.signal(signal.SIGTERM)
        self.assertEqual(r.wait(), 1, r.text())
        s = summary(out)
        self.assertEqual(s["outcome"], "aborted")
        self.assertEqual(s["tasks"][0]["outcome"], "aborted")
        self.assertIsNone(s["sim_time_s"], "no simulator: no simulated time")
        events = self.assert_log_complete(out)
        # The Wait request was aborted: its INTERRUPTED reply is in the log.
        statuses = [lcmlog.reply_header(e.data)[2] for e in events
                    if e.channel == "HIBRE/example/reply"]
        self.assertIn(4, statuses)
        self.assert_nothing_left(out)


class WallClockPolicies(Tmp):
    def test_timeouts_retries_and_skips_on_the_example_module(self):
        mission = self.write("m.yaml", f"""world: {WORLD}
clock: wall
timeout_s: 30
modules:
  - name: example
    binary: hibre-example
tasks:
  - {{name: out, module: example, service: MoveTo, args: {{target: 0.3, speed: 1.0}}, timeout_s: 3}}
  - name: too-long
    module: example
    service: Wait
    args: {{duration_s: 10}}
    timeout_s: 0.4
    on_exception: {{timeout: {{retry: 1, then: skip}}}}
  - {{name: far, module: example, service: MoveTo, args: {{target: 1000, speed: 1.0}}, timeout_s: 3,
     on_exception: {{too_far: skip}}}}
  - {{name: back, module: example, service: MoveTo, args: {{target: 0.0, speed: 1.0}}, timeout_s: 3}}
""")
        out = self.path("out")
        t0 = time.time()
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 0, err)
        s = summary(out)
        self.assertEqual(s["outcome"], "reached")
        got = [(t["name"], t["outcome"], t["attempts"], t.get("exception")) for t in s["tasks"]]
        self.assertEqual(got, [("out", "done", 1, None), ("too-long", "skipped", 2, "timeout"),
                               ("far", "skipped", 1, "too_far"), ("back", "done", 1, None)])
        # Real time: two moves of 0.3 s (30 periods of 10 ms, give or take
        # one) and two timeouts of 0.4 s.
        self.assertGreater(s["wall_time_s"], 0.28 + 0.8 + 0.28)
        self.assertLess(time.time() - t0, 20)
        events = lcmlog.read_events(os.path.join(out, "run.lcmlog"))
        services = [lcmlog.request_header(e.data)[2] for e in events
                    if e.channel == "HIBRE/example/request"]
        self.assertGreaterEqual(services.count("Abort"), 2, "each timed-out Wait is aborted")
        self.assert_nothing_left(out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
