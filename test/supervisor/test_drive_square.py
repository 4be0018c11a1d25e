"""drive-square end to end: the supervisor starts the simulator, the base and
the laser driver in lockstep, in a private network namespace of its own,
drives the square with timed requests and records the run. The log must be
complete (every poster of every module, every request and reply) and
readable by LCM's own lcm-logplayer."""
import collections
import json
import os
import subprocess
import tempfile
import time
import unittest

import lcmlog
from supervisor_proc import BIN, run, summary, processes_of_run, wait_gone

REPLY_ACCEPTED, REPLY_DONE = 1, 2


class DriveSquare(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="hibre-drive-square-")
        cls.out = os.path.join(cls.tmp.name, "run")
        t0 = time.time()
        cls.code, cls.stderr = run("drive-square", "--out", cls.out)
        cls.wall = time.time() - t0
        cls.summary = summary(cls.out)
        cls.events = lcmlog.read_events(os.path.join(cls.out, "run.lcmlog"))
        cls.by_channel = collections.defaultdict(list)
        for e in cls.events:
            cls.by_channel[e.channel].append(e)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_mission_succeeds(self):
        s = self.summary
        self.assertEqual(self.code, 0, self.stderr)
        self.assertEqual(s["outcome"], "reached")
        self.assertTrue(s["success"], s["failed_criteria"])
        self.assertEqual([t["outcome"] for t in s["tasks"]], ["done"] * 8)
        self.assertEqual([t["name"] for t in s["tasks"]][:2], ["side-1", "turn-1"])
        print(f"\ndrive-square: sim {s['sim_time_s']} s in {s['wall_time_s']} s wall "
              f"(x{s['real_time_factor']:.1f} real time), {len(self.events)} messages, "
              f"whole run {self.wall:.2f} s")

    def test_the_figures_come_from_the_ground_truth(self):
        s = self.summary
        # Four 1 m sides (the turns are in place), back where it started.
        self.assertAlmostEqual(s["path_length_m"], 4.0, delta=0.1)
        self.assertLess(s["final_distance_from_start_m"], 0.3)
        self.assertEqual(s["collisions"], 0)
        # The room is 8 x 6 m and the square starts 1.5 m from the -x wall.
        self.assertGreater(s["min_clearance_m"], 0.5)
        self.assertLess(s["min_clearance_m"], 1.5)
        # 10 frames/s. The room has a target on its +x wall, but this mission
        # has none to look at (no desired points): the figures about it do
        # not apply and are null, not a count (issue 12, item 8).
        self.assertGreater(s["camera_frames"], 250)
        self.assertIsNone(s["features_out_of_view_frames"])
        self.assertIsNone(s["final_feature_error_px"])
        # Each side: 4 s of commands plus the base's deceleration.
        for t in s["tasks"]:
            expected = 4.0 if t["name"].startswith("side") else 3.14159265
            self.assertGreaterEqual(t["sim_time_s"], expected - 0.01, t)
            self.assertLess(t["sim_time_s"], expected + 0.6, t)
        self.assertAlmostEqual(sum(t["sim_time_s"] for t in s["tasks"]), s["sim_time_s"], delta=0.05)
        self.assertGreater(s["real_time_factor"], 1.0)

    def test_the_log_has_every_channel_of_the_run(self):
        channels = set(self.by_channel)
        for m in ("sim", "base", "sick"):
            self.assertIn(f"HIBRE/{m}/status", channels)
        for c in ("HIBRE/base/odometry", "HIBRE/sick/scan", "HIBRE/base/request", "HIBRE/base/reply",
                  "HIBRE_SIM/truth", "HIBRE_HW/encoders", "HIBRE_HW/laser", "HIBRE_HW/motors",
                  "HIBRE_HW/camera", "HIBRE/clock/tick", "HIBRE/clock/ack"):
            self.assertIn(c, channels)
        self.assertEqual(self.summary["log"]["events"], len(self.events))
        self.assertEqual([e.eventnum for e in self.events], list(range(len(self.events))))

    def test_every_poster_is_in_the_log_without_a_gap(self):
        # A poster's header.sequence grows by one at each publication, from 1:
        # a complete log has all of them, in order, for every poster.
        posters = [c for c in self.by_channel
                   if c.startswith("HIBRE/") and not c.endswith(("/request", "/reply"))
                   and not c.startswith("HIBRE/clock/")]
        self.assertGreaterEqual(len(posters), 5, posters)
        for c in posters:
            seq = [lcmlog.poster_sequence(e.data) for e in self.by_channel[c]]
            self.assertEqual(seq, list(range(1, len(seq) + 1)), c)
            self.assertGreater(len(seq), 100, c)

    def test_every_step_of_the_simulator_is_in_the_log(self):
        ticks = [int.from_bytes(e.data[8:16], "big") for e in self.by_channel["HIBRE/clock/tick"]]
        distinct = sorted(set(ticks))
        self.assertEqual(distinct, list(range(1, len(distinct) + 1)))
        truth_t = [int.from_bytes(e.data[8:16], "big") for e in self.by_channel["HIBRE_SIM/truth"]]
        self.assertEqual(truth_t, [5000 * (i + 1) for i in range(len(truth_t))])
        self.assertGreaterEqual(len(truth_t), len(distinct))

    def test_every_request_has_its_replies_in_the_log(self):
        requests = [lcmlog.request_header(e.data) for e in self.by_channel["HIBRE/base/request"]]
        replies = collections.defaultdict(set)
        for e in self.by_channel["HIBRE/base/reply"]:
            client, rid, status, _ = lcmlog.reply_header(e.data)
            replies[(client, rid)].add(status)
        sent = {(c, i): s for c, i, s in requests}
        services = collections.Counter(sent.values())
        self.assertEqual(services["SetVelocity"], 8)
        self.assertEqual(services["Stop"], 1)
        for key, service in sent.items():
            self.assertEqual(key[0], "supervisor")
            want = {REPLY_ACCEPTED, REPLY_DONE} if service == "SetVelocity" else {REPLY_DONE}
            self.assertEqual(replies[key], want, (key, service))

    def test_lcm_logplayer_plays_every_event_back(self):
        # lcm-logplayer publishes into LCM's own log-file provider: what it
        # read from the log is written out again, every event, exactly.
        replayed = os.path.join(self.tmp.name, "replayed.lcmlog")
        player = subprocess.run(["lcm-logplayer", "-s", "50", "-l", f"file://{replayed}?mode=w",
                                 os.path.join(self.out, "run.lcmlog")],
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(player.returncode, 0, player.stderr)
        again = lcmlog.read_events(replayed)
        os.remove(replayed)
        self.assertEqual(len(again), len(self.events))
        self.assertTrue(all(a.channel == b.channel and a.data == b.data
                            for a, b in zip(again, self.events)))

    def test_lcm_logplayer_plays_the_log_back_over_udp(self):
        # Played into this test's own namespace (the run had its own), the
        # status posters come out again, decoded by hibre-cli watch. (A few
        # hundred messages: hibre-cli watch's LCM queue holds 30.)
        channel = "HIBRE/sick/status"
        n = len(self.by_channel[channel])
        with tempfile.TemporaryFile("w+") as out:
            watch = subprocess.Popen([os.path.join(BIN, "hibre-cli"), "watch", channel,
                                      "-n", str(n), "--timeout", "60"],
                                     stdout=out, stderr=subprocess.PIPE, text=True)
            self.assertIn("listening", watch.stderr.readline())
            player = subprocess.run(["lcm-logplayer", "-e", channel,
                                     os.path.join(self.out, "run.lcmlog")],
                                    capture_output=True, text=True, timeout=60)
            self.assertEqual(player.returncode, 0, player.stderr)
            _, err = watch.communicate(timeout=60)
            self.assertEqual(watch.returncode, 0, err)
            out.seek(0)
            lines = [json.loads(l) for l in out.read().splitlines()]
        self.assertEqual(len(lines), n)
        self.assertEqual({l["type"] for l in lines}, {"hibre.module_status_t"})
        self.assertEqual([l["value"]["header"]["sequence"] for l in lines], list(range(1, n + 1)))
        self.assertEqual({l["value"]["module"] for l in lines}, {"sick"})

    def test_python_lcm_reads_the_log_when_installed(self):
        try:
            import lcm
        except ImportError:
            self.skipTest("Python's lcm package is not installed")
        log = lcm.EventLog(os.path.join(self.out, "run.lcmlog"), "r")
        self.assertEqual(sum(1 for _ in log), len(self.events))

    def test_no_process_is_left(self):
        pids = [p for m in self.summary["modules"] for p in m["pids"]]
        self.assertEqual(len(pids), 3)
        self.assertEqual(wait_gone(pids), [])
        self.assertEqual(processes_of_run(self.out), [])
        self.assertEqual({m["name"]: m["state"] for m in self.summary["modules"]},
                         {"sim": "stopped", "base": "stopped", "sick": "stopped"})
        self.assertEqual({m["last_exit"] for m in self.summary["modules"]}, {"exited with code 0"})

    def test_the_run_folder_has_the_modules_output(self):
        for f in ("sim.log", "base.log", "sick.log", "supervisor.log", "mission.yaml", "summary.json"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, f)), f)
        with open(os.path.join(self.out, "base.log")) as f:
            self.assertIn("hibre-base: running as 'base'", f.read())


class LockstepRunsRepeat(unittest.TestCase):
    def test_two_runs_give_the_same_odometry_and_truth(self):
        with tempfile.TemporaryDirectory(prefix="hibre-repeat-") as tmp:
            logs = []
            for i in range(2):
                out = os.path.join(tmp, f"run{i}")
                code, err = run("drive-square", "--out", out)
                self.assertEqual(code, 0, err)
                by = collections.defaultdict(list)
                for e in lcmlog.read_events(os.path.join(out, "run.lcmlog")):
                    if e.channel in ("HIBRE/base/odometry", "HIBRE_SIM/truth", "HIBRE_HW/motors"):
                        by[e.channel].append(e.data)
                logs.append(by)
                os.remove(os.path.join(out, "run.lcmlog"))
            for c in ("HIBRE/base/odometry", "HIBRE_SIM/truth", "HIBRE_HW/motors"):
                a, b = logs[0][c], logs[1][c]
                n = min(len(a), len(b))
                self.assertGreater(n, 1000)
                # Up to the last few, published while the processes stopped.
                self.assertLess(abs(len(a) - len(b)), 5, c)
                self.assertEqual(a[:n - 5], b[:n - 5], c)


if __name__ == "__main__":
    unittest.main(verbosity=2)
