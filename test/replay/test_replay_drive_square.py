"""replay on a fresh drive-square run (sim, base, sick): every logged message
reaches a subscriber again, in order; --channels/--from/--to select; base and
sick rerun identically and fail at the right tick on altered inputs; a cut
log is replayed up to the cut; hibre spy finds every type."""
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()
import lcm  # noqa: E402

OUT = tempfile.mkdtemp(prefix="hibre-replay-square-")
LOG = os.path.join(OUT, "run.lcmlog")
# The subscriber of these tests takes camera frames in bursts: a large receive buffer.
URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608"


def setUpModule():
    r = rc.run_mission("drive-square", OUT)
    assert r.returncode == 0, r.stdout + r.stderr


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


def received_during(*args):
    """Runs ./hibre replay ARGS while subscribed to every channel; returns
    ([(channel, data)] received in order, the replay's CompletedProcess)."""
    got = []
    lc = lcm.LCM(URL)
    sub = lc.subscribe(".*", lambda ch, data: got.append((ch, bytes(data))))
    sub.set_queue_capacity(100000)
    proc = subprocess.Popen([rc.HIBRE, "replay", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=rc.ENV)
    while proc.poll() is None:
        lc.handle_timeout(50)
    end = time.monotonic() + 1.0
    while time.monotonic() < end:
        lc.handle_timeout(50)
    out, err = proc.communicate()
    lc.unsubscribe(sub)
    # LCM's own start-up self test of each process: not the log's.
    return [g for g in got if g[0] != "LCM_SELF_TEST"], subprocess.CompletedProcess(
        proc.args, proc.returncode, out, err)


def logged(path, keep=lambda e: True):
    return [(e.channel, bytes(e.data)) for e in rc.events(path)
            if e.channel != "LCM_SELF_TEST" and keep(e)]


class Replay(unittest.TestCase):
    def test_every_message_reaches_a_subscriber_in_order(self):
        got, r = received_during(LOG, "--speed", "10")
        self.assertEqual(r.returncode, 0, r.stderr)
        expected = logged(LOG)
        self.assertGreater(len(expected), 30000)
        self.assertEqual(len(got), len(expected))
        self.assertTrue(got == expected, "messages differ or came out of order")
        self.assertRegex(r.stderr, r"replay: t = +30\.\d+ s, \d+ messages sent, 100\.0 % of the log")

    def test_channels_from_and_to_select_on_the_runs_clock(self):
        got, r = received_during(LOG, "--speed", "0", "--channels", "HIBRE/clock/tick",
                                 "--from", "10", "--to", "12")
        self.assertEqual(r.returncode, 0, r.stderr)
        tick_t = rc.decoder()["clock_tick_t"]
        utimes = [tick_t.decode(d).utime for ch, d in got]
        self.assertEqual({ch for ch, _ in got}, {"HIBRE/clock/tick"})
        # Ticks come when a module is due (every 10 ms, from 5 ms on).
        self.assertTrue(10_000_000 <= min(utimes) < 10_010_000, min(utimes))
        self.assertTrue(11_990_000 < max(utimes) <= 12_000_000, max(utimes))
        self.assertEqual(len(got), len(set(utimes)))

    def test_a_log_cut_at_a_random_byte_is_replayed_up_to_the_cut(self):
        size = os.path.getsize(LOG)
        cut_at = random.Random(os.getpid()).randrange(size // 5, size - size // 5)
        cut = os.path.join(OUT, "cut.lcmlog")
        with open(LOG, "rb") as src, open(cut, "wb") as dst:
            dst.write(src.read(cut_at))
        got, r = received_during(cut, "--speed", "10")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stderr, rf"byte \d+ of {cut_at}: the log is cut inside an event")
        expected = logged(cut)
        self.assertGreater(len(expected), 1000)
        self.assertTrue(got == expected, f"{len(got)} received, {len(expected)} before the cut")

    def test_a_damaged_event_is_skipped_and_the_rest_replayed(self):
        # An absurd channel length in one event's header, mid-log: LCM's own
        # Python reader would crash the process on it.
        import struct
        events = rc.events(LOG)
        victim = len(events) // 2
        offset = sum(28 + len(e.channel) + len(e.data) for e in events[:victim])
        bad = os.path.join(OUT, "damaged.lcmlog")
        shutil.copy(LOG, bad)
        with open(bad, "r+b") as f:
            f.seek(offset)
            self.assertEqual(f.read(4), b"\xed\xa1\xda\x01")
            f.seek(offset + 20)
            f.write(struct.pack(">i", 0x7FFFFFF0))
        got, r = received_during(bad, "--speed", "10")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"bytes {offset} to ", r.stderr)
        self.assertIn("damaged, skipped", r.stderr)
        expected = [(e.channel, bytes(e.data)) for i, e in enumerate(events)
                    if i != victim and e.channel != "LCM_SELF_TEST"]
        self.assertTrue(got == expected, f"{len(got)} received, {len(expected)} expected")

    def test_bad_arguments_are_clear(self):
        r = rc.hibre("replay", os.path.join(OUT, "nothing.lcmlog"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("nothing.lcmlog: no such file", r.stderr)
        r = rc.hibre("replay", LOG, "--channels", "HIBRE/(")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--channels: not a regular expression", r.stderr)


class RunPlots(unittest.TestCase):
    def test_run_draws_the_plots_and_keeps_the_supervisors_exit_code(self):
        self.assertTrue(os.path.isfile(os.path.join(OUT, "plots", "path.svg")))
        with open(os.path.join(rc.SOURCE, "supervisor", "missions", "drive-square.yaml")) as f:
            text = f.read()
        mission = os.path.join(OUT, "too-slow.yaml")
        with open(mission, "w") as f:  # a criterion it cannot meet: the run fails (exit 1)
            f.write(text.replace("\nsuccess:\n", "\nsuccess:\n  max_sim_time_s: 1\n"))
        failed = os.path.join(OUT, "failed")
        r = rc.hibre("run", mission, "--out", failed, "--no-progress", "--dead-after", "5")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertTrue(os.path.isfile(os.path.join(failed, "plots", "speeds.png")))
        # The last line says where the plots are (the supervisor has said where the log and summary are).
        self.assertIn(f"hibre: plots {os.path.join(failed, 'plots')} (", r.stderr)
        self.assertIn("speeds", r.stderr.splitlines()[-1])
        unplotted = os.path.join(OUT, "unplotted")
        r = rc.hibre("run", mission, "--out", unplotted, "--no-progress", "--no-plot", "--dead-after", "5")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertTrue(os.path.isfile(os.path.join(unplotted, "run.lcmlog")))
        self.assertFalse(os.path.exists(os.path.join(unplotted, "plots")))


class Verify(unittest.TestCase):
    def test_base_and_sick_rerun_identically(self):
        tick_t = rc.decoder()["clock_tick_t"]
        ticks = len({tick_t.decode(e.data).tick for e in rc.events(LOG) if e.channel == "HIBRE/clock/tick"})
        self.assertGreater(ticks, 2900)  # 30 s at 100 ticks/s (the base's period)
        for module in ("base", "sick"):
            r = rc.hibre("replay", LOG, "--verify", module, "-q")
            self.assertEqual(r.returncode, 0, f"{module}: {r.stdout}{r.stderr}")
            self.assertIn(f"identical: {module} over {ticks} ticks", r.stdout)

    def _altered(self, name, channel, change):
        d = os.path.join(OUT, name)
        os.makedirs(d)
        shutil.copy(os.path.join(OUT, "mission.yaml"), d)
        bad = os.path.join(d, "run.lcmlog")
        return bad, rc.alter(LOG, bad, channel, 2500, change)

    def test_altered_encoders_fail_at_the_first_odometry_after_them(self):
        def slip(m):
            m.left_wheel_angle += 0.05
        bad, fed = self._altered("encoders", "HIBRE_HW/encoders", slip)
        expected = rc.first_output_tick_from(bad, {"HIBRE/base/odometry"}, "base", fed)
        r = rc.hibre("replay", bad, "--verify", "base", "-q")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertRegex(r.stdout, rf"^differs: HIBRE/base/odometry at tick {expected}: ")

    def test_altered_laser_fails_at_the_first_scan_after_it(self):
        def shorten(m):
            m.ranges = [r * 0.5 for r in m.ranges]
        bad, fed = self._altered("laser", "HIBRE_HW/laser", shorten)
        expected = rc.first_output_tick_from(bad, {"HIBRE/sick/scan"}, "sick", fed)
        r = rc.hibre("replay", bad, "--verify", "sick", "-q")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertRegex(r.stdout, rf"^differs: HIBRE/sick/scan at tick {expected}: ranges\[\d+\]: ")


class Spy(unittest.TestCase):
    def test_debian_lcm_spy_fails_and_hibre_spy_finds_every_type(self):
        if os.path.exists("/usr/bin/lcm-spy"):
            r = subprocess.run(["/usr/bin/lcm-spy"], capture_output=True, text=True, timeout=60)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("-Xincgc", r.stdout + r.stderr)
        r = rc.hibre("spy", "--check", timeout=200)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        n = len([f for f in os.listdir(os.path.join(rc.SOURCE, "lcmtypes")) if f.endswith(".lcm")])
        self.assertIn(f"lcm-spy decodes {n} of {n} hibre types", r.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
