"""hibre-pancomp as a process, fed over LCM with the CLI (odometry, the
tracker's features, AVOID's poster): its q^rep holds the target's image
still to first order under the base's repulsive motion. Checked here
independently of the C++ core: the target's points are placed in the world,
the robot (hibre2bis: r, DY, DX, a) is moved for a short dt by q^rep, and
the points are projected again. The image motion with the module's pan rate
is a small part of the motion without it, and no other pan rate does better
(eq. 10 is the least-squares one)."""
import json
import math
import os
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from hibre_proc import ModuleProcess, cli, cli_bg  # noqa: E402

R, DY, DX, A = 0.10, 0.25, 0.15, 0.10  # libs/robot/presets/hibre2bis.yaml
PAN = 0.3
POINTS = [(-0.15, -0.12), (0.05, -0.12), (0.05, 0.08), (-0.15, 0.08)]  # normalized, depth 1 m
Q_R = (1.5, 0.4)  # AVOID turning the base right while moving forward


def camera(x, y, theta, pan):
    """Optical centre and axes (x right, y down, z optical) in the world."""
    h = theta + pan
    c = (x + DX * math.cos(theta) + A * math.cos(h), y + DX * math.sin(theta) + A * math.sin(h), 0.0)
    return c, (math.sin(h), -math.cos(h), 0.0), (0.0, 0.0, -1.0), (math.cos(h), math.sin(h), 0.0)


def dot(a, b):
    return sum(p * q for p, q in zip(a, b))


def world_points():
    c, ex, ey, ez = camera(0, 0, 0, PAN)
    return [tuple(c[k] + 1.0 * (x * ex[k] + y * ey[k] + ez[k]) for k in range(3)) for x, y in POINTS]


def image_motion(q_ri, q_le, q_pan, dt=1e-4):
    """|s(dt) - s(0)| / dt for the base moved by the wheels and the pan by q_pan."""
    v, w = R * (q_ri + q_le) / 2, R * (q_ri - q_le) / (2 * DY)
    c, ex, ey, ez = camera(v * dt, 0.0, w * dt, PAN + q_pan * dt)
    total = 0.0
    for (x0, y0), p in zip(POINTS, world_points()):
        d = tuple(p[k] - c[k] for k in range(3))
        x, y = dot(d, ex) / dot(d, ez), dot(d, ey) / dot(d, ez)
        total += (x - x0) ** 2 + (y - y0) ** 2
    return math.sqrt(total) / dt


def publish(channel, type_, value):
    r = cli("publish", channel, type_, json.dumps(value))
    assert r.returncode == 0, r.stderr


class PancompProcess(unittest.TestCase):
    def test_qrep_holds_the_image_still_to_first_order(self):
        with ModuleProcess("hibre-pancomp", "--name", "pancomp", "--clock", "wall") as m:
            m.wait_ready()
            qrep = None
            for _ in range(20):  # until a q^rep computed from these features (UDP: resend)
                watch = cli_bg("watch", "HIBRE/pancomp/qrep", "-n", "1", "--timeout", "3")
                now = int(time.time() * 1e6)
                publish("HIBRE/base/odometry", "hibre.odometry_t", {"header": {"utime": now}, "pan": PAN})
                publish("HIBRE/tracker/features", "hibre.features_t", {
                    "header": {"utime": now}, "state": "tracking", "valid": True, "n_points": 4,
                    "points": [{"x": x, "y": y, "valid": True, "status": "ok"} for x, y in POINTS]})
                publish("HIBRE/avoid/avoid", "hibre.avoid_state_t",
                        {"header": {"utime": now}, "active": True, "mode": "repulse", "q_rep": list(Q_R)})
                out, _ = watch.communicate(timeout=10)
                if out.strip():
                    qrep = json.loads(out.strip().splitlines()[-1])
                    qrep = qrep.get("value", qrep)  # watch prints {channel, type, value}, or the value
                    if qrep["pan_used"] == "cancel":
                        break
            self.assertIsNotNone(qrep, "no q^rep came")
            self.assertEqual(qrep["pan_used"], "cancel", qrep)
            self.assertTrue(qrep["active"])
            q_ri, q_le, q_pan = qrep["q_rep"]
            self.assertEqual((q_ri, q_le), Q_R)
            alone = image_motion(q_ri, q_le, 0.0)
            compensated = image_motion(q_ri, q_le, q_pan)
            print(f"pancomp: image motion alone {alone:.4f}, compensated {compensated:.4f} (1/s), q_pan {q_pan:.4f}")
            self.assertLess(compensated, 0.25 * alone)
            for dq in (-0.05, 0.05):  # the least-squares pan rate: any other leaves more motion
                self.assertLess(compensated, image_motion(q_ri, q_le, q_pan + dq))
            self.assertEqual(m.stop(), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
