"""hibre-sim, hibre-base and hibre-sick as processes in lockstep: a square
driven with `hibre call`, odometry against the ground truth; the laser scan
through the SICK driver; bad hardware input does not bring anything down."""
import json
import math
import os
import unittest

from hibre_proc import ModuleProcess, cli

WORLD = os.path.join(os.environ.get("HIBRE_SOURCE_DIR", ".."), "sim", "worlds", "empty_room.yaml")


def output(r):
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)["output"]


def poster(channel):
    r = cli("watch", channel, "-n", "1", "--timeout", "10")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.splitlines()[0])["value"]


class Rig:
    def __init__(self, *sim_params):
        params = []
        for p in sim_params:
            params += ["--param", p]
        self.base = ModuleProcess("hibre-base", "--clock", "sim")
        self.sick = ModuleProcess("hibre-sick", "--clock", "sim")
        self.sim = ModuleProcess("hibre-sim", "--world", WORLD, "--clock", "sim",
                                 "--modules", "base,sick", *params, name="sim")
        for m in (self.base, self.sick, self.sim):
            m.wait_ready()

    def close(self):
        codes = [m.stop() for m in (self.sim, self.base, self.sick)]
        for m in (self.sim, self.base, self.sick):
            m.proc.stdout.close()
        return codes


def drive_square(side_s=4.0, v=0.25):
    for _ in range(4):
        output(cli("call", "base", "SetVelocity",
                   json.dumps({"v": v, "w": 0.0, "pan_rate": 0.0, "duration_s": side_s}),
                   "--timeout", "60"))
        output(cli("call", "base", "SetVelocity",
                   json.dumps({"v": 0.0, "w": 0.5, "pan_rate": 0.0, "duration_s": math.pi}),
                   "--timeout", "60"))


class SquareInLockstep(unittest.TestCase):
    def check_square(self, slip_std, tolerance):
        rig = Rig(f"slip_std={slip_std}", "seed=3")
        try:
            start = output(cli("call", "sim", "GetTruth"))
            drive_square()
            truth = output(cli("call", "sim", "GetTruth"))
            odo = poster("HIBRE/base/odometry")
            # Odometry is in its own frame (starting at 0 facing +x); the
            # world start pose is (x0, y0, theta0 = 0) in empty_room.
            dx_true, dy_true = truth["x"] - start["x"], truth["y"] - start["y"]
            self.assertLess(math.hypot(odo["x"] - dx_true, odo["y"] - dy_true), tolerance)
            self.assertLess(abs(math.remainder(odo["theta"] - (truth["theta"] - start["theta"]),
                                               2 * math.pi)), tolerance)
            self.assertFalse(truth["collision"])
            return math.hypot(dx_true, dy_true), odo
        finally:
            self.assertEqual(rig.close(), [0, 0, 0])

    def test_without_slip_odometry_equals_the_truth(self):
        closing, odo = self.check_square(0.0, 1e-6)
        self.assertLess(closing, 0.05)  # back near the start
        self.assertEqual(odo["command_source"], "none")

    def test_with_slip_odometry_agrees_within_the_slip(self):
        # 2 % wheel slip over 4 m of travel and 2 pi of turning.
        self.check_square(0.02, 0.25)


class SensorsThroughTheDrivers(unittest.TestCase):
    def test_scan_reaches_the_sick_poster_and_garbage_is_survived(self):
        rig = Rig()
        try:
            scan = poster("HIBRE/sick/scan")
            self.assertEqual(scan["n"], 361)
            # Facing +x from x=-2.5 in a room whose far wall is at x=3.95:
            # the middle beam sees it about 6.45 m ahead (minus the laser's mounting).
            self.assertGreater(scan["ranges"][180], 5.5)
            self.assertLess(scan["ranges"][180], 6.6)
            # A sweep with NaN and a sweep of the wrong size on the hardware channel.
            bad = {"utime": 1, "angle_min": -1.5708, "angle_increment": 0.0087266,
                   "range_max": 8.0, "ranges": ["nan"] * 361}
            self.assertEqual(cli("publish", "HIBRE_HW/laser", "hw_laser_t", json.dumps(bad)).returncode, 0)
            bad["ranges"] = [1.0] * 10
            self.assertEqual(cli("publish", "HIBRE_HW/laser", "hw_laser_t", json.dumps(bad)).returncode, 0)
            # A motor command of NaN: the simulator ignores it.
            self.assertEqual(cli("publish", "HIBRE_HW/motors", "hw_motors_t",
                                 '{"q_ri": "nan", "q_le": 1}').returncode, 0)
            status = {m["module"]: m for m in json.loads(cli("status", "--once", "--json").stdout)}
            self.assertEqual(set(status), {"base", "sick", "sim"})
            self.assertEqual(poster("HIBRE/sick/scan")["n"], 361)
            self.assertFalse(output(cli("call", "sim", "GetTruth"))["collision"])
        finally:
            self.assertEqual(rig.close(), [0, 0, 0])


if __name__ == "__main__":
    unittest.main(verbosity=2)
