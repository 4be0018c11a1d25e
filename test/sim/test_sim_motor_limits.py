"""hibre-sim's motors saturate whatever sends the command: 50 rad/s and 1e300
published straight on HIBRE_HW/motors with `hibre publish` (no base driver in
between) move the robot within hibre2bis's limits only, as the ground truth
shows (wheels 6 rad/s and 10 rad/s^2 with r = 0.1 m, DY = 0.25 m: |v| <= 0.6
m/s, |w| <= 2.4 rad/s; the pan 1.2 rad/s). The simulator runs on the wall
clock, as real motors would; nothing here depends on how fast it runs: every
check holds between any two truth samples, whatever their spacing."""
import json
import math
import os
import time
import unittest

from hibre_proc import ModuleProcess, cli, cli_bg

WORLD = os.path.join(os.environ.get("HIBRE_SOURCE_DIR", ".."), "sim", "worlds", "empty_room.yaml")
R, DY = 0.1, 0.25
WHEEL_MAX, ACCEL_MAX, PAN_RATE_MAX = 6.0, 10.0, 1.2
WINDOW = 0.01  # the motors' acceleration window (sim parameter motor_accel_window_s)
EPS = 1e-9


def publish_for(seconds, q_ri, q_le, q_pan):
    """Sends the command every 0.1 s for `seconds`, as a (wild) driver would."""
    cmd = json.dumps({"q_ri": q_ri, "q_le": q_le, "q_pan": q_pan})
    end = time.time() + seconds
    while time.time() < end:
        r = cli("publish", "HIBRE_HW/motors", "hw_motors_t", cmd)
        assert r.returncode == 0, r.stderr
        time.sleep(0.1)


class WildCommandsStayWithinTheLimits(unittest.TestCase):
    def test_50_and_1e300_rad_s(self):
        # A long motor timeout: a slow machine's gaps between publishes must
        # not stop the motors (the limits are what is tested here).
        sim = ModuleProcess("hibre-sim", "--world", WORLD, "--clock", "wall",
                            "--param", "camera_rate_hz=0", "--param", "motor_timeout_s=5", name="sim")
        try:
            sim.wait_ready()
            interface = json.loads(cli("list", "sim", "--json").stdout)
            self.assertEqual([i["channel"] for i in interface["inputs"]], ["HIBRE_HW/motors"])
            self.assertEqual(sorted(o["channel"] for o in interface["outputs"]),
                             ["HIBRE_HW/camera", "HIBRE_HW/encoders", "HIBRE_HW/laser", "HIBRE_SIM/truth"])
            watch = cli_bg("watch", "HIBRE_SIM/truth", "-n", "1000", "--timeout", "60")
            assert "listening" in watch.stderr.readline()
            # Forward at 50 rad/s (the robot would go 5 m/s), the pan at 50 rad/s;
            # then spinning at 1e300 (1.2 rad in 0.3 s without limits), the pan back.
            publish_for(1.5, 50, 50, 50)
            publish_for(1.5, 1e300, -1e300, -1e300)
            out, err = watch.communicate(timeout=90)
            self.assertEqual(watch.returncode, 0, err)
        finally:
            self.assertEqual(sim.stop(), 0)
            sim.proc.stdout.close()
        truth = [json.loads(line)["value"] for line in out.splitlines()]
        self.assertEqual(len(truth), 1000)
        self.check_within_limits(truth)

    def check_within_limits(self, truth):
        v_max = R * WHEEL_MAX
        w_max = R * 2 * WHEEL_MAX / (2 * DY)
        for t in truth:
            self.assertLessEqual(abs(t["v"]), v_max + EPS, t)
            self.assertLessEqual(abs(t["w"]), w_max + EPS, t)
            self.assertLessEqual(abs(t["pan"]), 2.6 + EPS, t)
        # The limits were reached: the commands took effect.
        self.assertGreater(max(t["v"] for t in truth), v_max - 0.01)
        self.assertGreater(max(abs(t["w"]) for t in truth), w_max - 0.01)
        # Between any two samples L apart: speeds change by at most
        # a (L + window) per wheel, the pan turns at most 1.2 L.
        for a, b in zip(truth, truth[1:]):
            dt = (b["utime"] - a["utime"]) * 1e-6
            self.assertGreater(dt, 0)
            budget = ACCEL_MAX * (dt + WINDOW)
            self.assertLessEqual(abs(b["v"] - a["v"]), R * budget + EPS, (a, b))
            self.assertLessEqual(abs(b["w"] - a["w"]), R * 2 * budget / (2 * DY) + EPS, (a, b))
            self.assertLessEqual(abs(b["pan"] - a["pan"]), PAN_RATE_MAX * dt + EPS, (a, b))
        for a, b in zip(truth, truth[60:]):  # 0.3 s apart
            dt = (b["utime"] - a["utime"]) * 1e-6
            self.assertLessEqual(abs(b["x"] - a["x"]), v_max * dt + EPS)
            turned = math.remainder(b["theta"] - a["theta"], 2 * math.pi)
            self.assertLessEqual(abs(turned), w_max * dt + EPS)


if __name__ == "__main__":
    unittest.main(verbosity=2)
