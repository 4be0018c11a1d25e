"""hibre-sim and hibre-lines as processes in lockstep. On a world with one
wall on the robot's left that ends 7 m ahead: TrackLine (sent with the CLI)
is DONE with the wall/floor boundary, whose (rho, theta) and end match the
projection of the wall computed here from the simulator's ground truth and
hibre2bis's camera; the line poster goes on tracking while the robot drives
along the wall; a bad side is bad_request, the other side not_detected, Stop
makes it idle. In sim/worlds/corridor.yaml (four walls in view): the left
wall's line, then, the pan turned to the right, the right wall's."""
import json
import math
import os
import tempfile
import unittest

from hibre_proc import ModuleProcess, cli

# hibre2bis (libs/robot/presets/hibre2bis.yaml): the pan axis 0.15 m ahead of
# the wheels' middle, the optical centre 0.10 m ahead of it, 1.05 m high;
# hibre-sim's camera: f = 600 px, 640x480.
PAN_AXIS, CAMERA_FORWARD, H = 0.15, 0.10, 1.05
PX, U0, V0 = 600.0, 320.0, 240.0
WALL_FACE_Y, WALL_END_X = 0.95, 7.0  # the wall from (-1, 1) to (7, 1), 0.1 m thick

WORLD = """\
name: lines_wall
robot:
  preset: hibre2bis
  start: {x: 0.0, y: 0.0, theta: 0.0, pan: 0.35}
appearance: {floor_gray: 50, background_gray: 150}
walls:
  - {from: [-1.0, 1.0], to: [7.0, 1.0], thickness: 0.1, height: 2.5, gray: 200}
"""


def camera(truth):
    """The optical centre (x, y) and the optical axis' yaw in the world."""
    yaw = truth["theta"] + truth["pan"]
    x = truth["x"] + PAN_AXIS * math.cos(truth["theta"]) + CAMERA_FORWARD * math.cos(yaw)
    y = truth["y"] + PAN_AXIS * math.sin(truth["theta"]) + CAMERA_FORWARD * math.sin(yaw)
    return x, y, yaw


def expected_line(truth, face_y=WALL_FACE_Y):
    """(rho, theta) of a wall's face y = face_y (running along +x) on the
    floor, in the lines module's convention (modules/lines/README.md): the
    floor line is X cos a - Z sin a = d in the camera's horizontal frame, with
    a the angle from the optical axis (a = yaw) and d the signed distance,
    positive on the right (d = cy - face_y); its image is
    x h cos a - y d = h sin a, with the normal turned up (theta in (-pi, 0])."""
    cx, cy, yaw = camera(truth)
    d, a = cy - face_y, yaw
    A, B, R = H * math.cos(a), -d, H * math.sin(a)
    k = math.hypot(A, B)
    theta, rho = math.atan2(B / k, A / k), R / k
    if math.sin(theta) > 0:
        theta, rho = math.atan2(-B / k, -A / k), -rho
    return rho, theta


def corner_px(truth):
    cx, cy, yaw = camera(truth)
    dx, dy = WALL_END_X - cx, WALL_FACE_Y - cy
    z = dx * math.cos(yaw) + dy * math.sin(yaw)
    x = dx * math.sin(yaw) - dy * math.cos(yaw)
    return U0 + PX * x / z, V0 + PX * H / z


def call(*args, timeout=60):
    r = cli("call", "lines", *args, "--timeout", str(timeout))
    return r.returncode, (json.loads(r.stdout) if r.stdout.strip() else {}), r.stderr


def watch(channel, n=1):
    r = cli("watch", channel, "-n", str(n), "--timeout", "30", timeout=60)
    assert r.returncode == 0, r.stderr
    return [json.loads(line)["value"] for line in r.stdout.splitlines()]


class SimAndLines(unittest.TestCase):
    """hibre-sim (lockstep, light image noise, the motors stop 2 s after a
    command) and hibre-lines on the class's world."""
    world_text = None
    world_path = None

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        world = cls.world_path
        if cls.world_text:
            world = os.path.join(cls.dir.name, "world.yaml")
            with open(world, "w") as f:
                f.write(cls.world_text)
        cls.lines = ModuleProcess("hibre-lines", "--clock", "sim")
        cls.sim = ModuleProcess("hibre-sim", "--world", world, "--clock", "sim", "--modules", "lines",
                                "--param", "image_noise=4", "--param", "motor_timeout_s=2", name="sim")
        for m in (cls.lines, cls.sim):
            m.wait_ready()

    @classmethod
    def tearDownClass(cls):
        codes = [m.stop() for m in (cls.sim, cls.lines)]
        for m in (cls.sim, cls.lines):
            m.proc.stdout.close()
        cls.dir.cleanup()
        assert codes == [0, 0], codes

    def check_line(self, line, truth, face_y=WALL_FACE_Y, side="left", tolerance_px=1.0):
        rho, theta = expected_line(truth, face_y)
        self.assertEqual(line["state"], "tracking", line)
        self.assertTrue(line["valid"])
        self.assertEqual(line["side"], side)
        self.assertEqual(math.cos(line["theta"]) < 0, side == "left")
        self.assertAlmostEqual(line["theta"], theta, delta=0.003)
        # rho in pixels of the normalized plane: tolerance_px / f.
        self.assertAlmostEqual(line["rho"], rho, delta=tolerance_px / PX + 0.003 * abs(rho))
        self.assertLess(line["v1"], line["v2"])  # 1 is the far end


class LinesInTheSimulator(SimAndLines):
    world_text = WORLD

    def test_1_track_line_then_drive_along_the_wall(self):
        code, reply, err = call("TrackLine", json.dumps({"side": "left", "timeout_s": 5}))
        self.assertEqual(code, 0, err)
        self.assertEqual(reply["status"], "DONE")
        done = reply["output"]
        self.assertTrue(done["detected_this_frame"])
        self.assertTrue(done["end_visible"], done)
        # The robot stands still: its truth is the frame's.
        truth = watch("HIBRE_SIM/truth")[0]
        self.check_line(done, truth)
        u, v = corner_px(truth)
        self.assertLess(math.hypot(done["end_u"] - u, done["end_v"] - v), 3.0, (done, u, v))

        # Forward at 0.2 m/s for the motors' 2 s timeout (simulated time):
        # the boundary is tracked all along, with no loss.
        r = cli("publish", "HIBRE_HW/motors", "hw_motors_t", json.dumps({"q_ri": 2.0, "q_le": 2.0, "q_pan": 0.0}))
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = watch("HIBRE/lines/line", 40)
        self.assertTrue(all(m["state"] == "tracking" and m["valid"] for m in lines))
        self.assertEqual(lines[-1]["losses"], 0)
        self.assertEqual(lines[-1]["detections"], 1)
        # Stopped again (the motors timed out): the line against the new pose.
        truth = watch("HIBRE_SIM/truth")[0]
        self.assertGreater(truth["x"], 0.3)
        line = watch("HIBRE/lines/line")[0]
        self.check_line(line, truth)
        u, v = corner_px(truth)
        self.assertTrue(line["end_visible"])
        self.assertLess(math.hypot(line["end_u"] - u, line["end_v"] - v), 3.0, (line, u, v))

    def test_2_bad_requests(self):
        code, reply, _ = call("TrackLine", json.dumps({"side": "up", "timeout_s": 1}))
        self.assertEqual(code, 3)
        self.assertEqual(reply["exception"], "bad_request")
        self.assertIn("up", reply["message"])
        # No right wall in this world: not_detected within the (simulated) timeout.
        code, reply, _ = call("TrackLine", json.dumps({"side": "right", "timeout_s": 1}))
        self.assertEqual(code, 3)
        self.assertEqual(reply["exception"], "not_detected")
        code, reply, err = call("Stop")
        self.assertEqual(code, 0, err)
        self.assertEqual(watch("HIBRE/lines/line", 2)[-1]["state"], "idle")


class LinesInTheCorridor(SimAndLines):
    world_path = os.path.join(os.environ.get("HIBRE_SOURCE_DIR", ".."), "sim", "worlds", "corridor.yaml")

    def test_left_then_right(self):
        # corridor.yaml: the robot at the origin along +x, pan 0; its walls'
        # faces at y = 1.15 (left) and y = -1.15 (right). Turn the pan left
        # by 0.6 rad (0.3 rad/s for the motors' 2 s), then track the left wall.
        turn = cli("publish", "HIBRE_HW/motors", "hw_motors_t", json.dumps({"q_ri": 0, "q_le": 0, "q_pan": 0.3}))
        self.assertEqual(turn.returncode, 0, turn.stderr)
        watch("HIBRE_HW/camera", 40)  # 4 s of simulated time: the pan has stopped
        code, reply, err = call("TrackLine", json.dumps({"side": "left", "timeout_s": 5}))
        self.assertEqual(code, 0, err)
        truth = watch("HIBRE_SIM/truth")[0]
        self.assertAlmostEqual(truth["pan"], 0.6, delta=0.05)
        self.check_line(reply["output"], truth, face_y=1.15)
        self.assertFalse(reply["output"]["end_visible"])  # the corner (9.6 m) is out of view at this pan
        # The pan to the right (-0.6 rad), and the right wall.
        turn = cli("publish", "HIBRE_HW/motors", "hw_motors_t", json.dumps({"q_ri": 0, "q_le": 0, "q_pan": -0.6}))
        self.assertEqual(turn.returncode, 0, turn.stderr)
        watch("HIBRE_HW/camera", 40)
        code, reply, err = call("TrackLine", json.dumps({"side": "right", "timeout_s": 5}))
        self.assertEqual(code, 0, err)
        truth = watch("HIBRE_SIM/truth")[0]
        self.assertAlmostEqual(truth["pan"], -0.6, delta=0.05)
        self.check_line(reply["output"], truth, face_y=-1.15, side="right")
        line = watch("HIBRE/lines/line")[0]
        self.check_line(line, truth, face_y=-1.15, side="right")


if __name__ == "__main__":
    unittest.main()
