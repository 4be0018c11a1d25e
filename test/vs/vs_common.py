"""Shared by the visual-servoing mission tests: run a mission with the
supervisor, read its summary.json and its run.lcmlog (LCM's log format, read
here without the lcm package), decode messages with the Python types lcm-gen
made at build time, and measure the figures the tests check from the
simulator's ground truth."""
import json
import math
import os
import struct
import subprocess
import sys

from hibre_proc import BIN

sys.path.insert(0, os.path.join(BIN, "..", "lcmtypes", "python"))
import hibre  # noqa: E402  (lcm-gen's package: hibre.ground_truth_t, ...)
from hibre import ground_truth_t, servo_state_t, features_t  # noqa: E402

# hibre-sim's camera (the servo's and tracker's defaults).
PX, PY, U0, V0 = 600.0, 600.0, 320.0, 240.0
WIDTH, HEIGHT = 640, 480
# The goal view of every mission here (supervisor/missions/fig*.yaml, goto4.yaml).
S_STAR = [(260.0, 180.0), (380.0, 180.0), (380.0, 300.0), (260.0, 300.0)]

_SYNC = 0xEDA1DA01


def read_log(path, channels):
    """Yields (channel, log utime, payload) for the events on `channels` of an
    LCM log file. Other events are skipped without reading their data."""
    with open(path, "rb") as f:
        while True:
            head = f.read(28)
            if len(head) < 28:
                return
            sync, _event, utime, clen, dlen = struct.unpack(">IqqII", head)
            if sync != _SYNC:
                raise ValueError(f"{path}: bad sync word at offset {f.tell() - 28}")
            channel = f.read(clen).decode()
            if channel in channels:
                yield channel, utime, f.read(dlen)
            else:
                f.seek(dlen, 1)


def run_mission(name, out_dir, timeout=280, extra=()):
    """Runs `hibre-supervisor run NAME --out OUT_DIR [EXTRA...]`; returns (exit
    code, summary dict, the supervisor's output)."""
    # --dead-after: the machine these tests run on may be busy; a module that
    # publishes no status for 0.5 s of wall time is not dead here.
    proc = subprocess.run([os.path.join(BIN, "hibre-supervisor"), "run", name, "--out", out_dir,
                           "--no-progress", "--dead-after", "5", *extra], capture_output=True, text=True,
                          timeout=timeout)
    summary_file = os.path.join(out_dir, "summary.json")
    summary = None
    if os.path.exists(summary_file):
        with open(summary_file) as f:
            summary = json.load(f)
    return proc.returncode, summary, proc.stdout + proc.stderr



def run_reached_safely(test, name, out_dir, timeout=290, extra=()):
    """Runs mission `name` (run_mission) and asserts what every navigation
    mission must show in its summary: reached, a success, exit 0, no
    collision and a clearance of 0.05 m at least; returns the summary."""
    rc, summary, log = run_mission(name, out_dir, timeout=timeout, extra=extra)
    test.assertIsNotNone(summary, log)
    test.assertEqual(summary["outcome"], "reached", log[-3000:])
    test.assertTrue(summary["success"], summary.get("failed_criteria"))
    test.assertEqual(rc, 0, log[-3000:])
    test.assertEqual(summary["collisions"], 0)
    test.assertGreaterEqual(summary["min_clearance_m"], 0.05)
    return summary

class Run:
    """The decoded posters and truth of a run, and figures measured from them."""

    def __init__(self, out_dir):
        self.dir = out_dir
        self.truth = []      # ground_truth_t, in time order
        self.servo = []      # servo_state_t of HIBRE/servo/servo
        self.features = []   # features_t of HIBRE/tracker/features
        self.frames = []     # utime of every camera frame (image_t.utime)
        wanted = {"HIBRE_SIM/truth", "HIBRE/servo/servo", "HIBRE/tracker/features", "HIBRE_HW/camera"}
        for channel, _t, data in read_log(os.path.join(out_dir, "run.lcmlog"), wanted):
            if channel == "HIBRE_SIM/truth":
                self.truth.append(ground_truth_t.decode(data))
            elif channel == "HIBRE/servo/servo":
                self.servo.append(servo_state_t.decode(data))
            elif channel == "HIBRE/tracker/features":
                self.features.append(features_t.decode(data))
            else:  # image_t: fingerprint (8 bytes), then utime: the frame itself is not needed
                self.frames.append(struct.unpack(">q", data[8:16])[0])
        self.truth_at = {t.utime: t for t in self.truth}

    def servoing(self):
        """The servo's posters while it drove the robot (state servoing)."""
        return [s for s in self.servo if s.state == "servoing"]

    def servo_span(self):
        """(first, last) sim utime of the GotoObject task's posters (any state but idle)."""
        active = [s.header.utime for s in self.servo if s.state != "idle"]
        return (min(active), max(active)) if active else (None, None)

    def frame_truths(self, start=None, end=None):
        """The truth of every camera frame (the projected dots as the camera saw them),
        within [start, end] (sim utime) when given."""
        out = []
        for t in self.frames:
            if (start is not None and t < start) or (end is not None and t > end):
                continue
            if t in self.truth_at:
                out.append(self.truth_at[t])
        return out


def points(truth):
    return [(p[0], p[1]) for p in truth.points_px]


def all_in_image(truth, margin=0.0):
    """Every dot in front of the camera and at least `margin` px inside the image."""
    return all(truth.points_in_view) and all(
        margin <= u <= WIDTH - 1 - margin and margin <= v <= HEIGHT - 1 - margin for u, v in points(truth))


def feature_error_px(truth):
    """max_i |e_i| in pixels of the true projections against S_STAR."""
    return max(max(abs(u - us), abs(v - vs)) for (u, v), (us, vs) in zip(points(truth), S_STAR))


def cog_offset_px(truth):
    """Distance of the target's centre of gravity (mean of its dots) from the image centre."""
    pts = points(truth)
    cu = sum(u for u, _ in pts) / len(pts)
    cv = sum(v for _, v in pts) / len(pts)
    return math.hypot(cu - U0, cv - V0)


def path_length(truths):
    return sum(math.hypot(b.x - a.x, b.y - a.y) for a, b in zip(truths, truths[1:]))


def report(name, figures):
    """Prints the figures one per line (ctest --output-on-failure / -V shows them)."""
    for k, v in figures.items():
        print(f"{name}: {k} = {v}")
