"""tools/py/hibre_tools/logdiff.py on hand-made logs: camera frames compare
by their decoded pixels (a PNG and the raw bytes of the same frame agree),
other messages by their bytes, channel by channel in order; status posters
are left out; a differing message or a missing one is reported, exit 1."""
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()
from hibre_tools import logdiff  # noqa: E402

T = rc.decoder()
W, H = 8, 4
PIXELS = bytes((3 * i) % 251 for i in range(W * H))


def frame(fmt, pixels=PIXELS):
    m = T["image_t"]()
    m.utime, m.width, m.height, m.format = 100, W, H, fmt
    if fmt == "png":
        from PIL import Image
        buf = io.BytesIO()
        Image.frombytes("L", (W, H), pixels).save(buf, format="PNG")
        m.data = buf.getvalue()
    else:
        m.data = pixels
    m.size = len(m.data)
    return m.encode()


def odometry(x):
    m = T["odometry_t"]()
    m.x = x
    return m.encode()


class LogDiff(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="hibre-logdiff-")

    def log(self, name, events):
        path = os.path.join(self.dir, name)
        rc.write_log(path, [(i, ch, data) for i, (ch, data) in enumerate(events)])
        return path

    def run_diff(self, a, b, *extra):
        out = io.StringIO()
        old, sys.stdout = sys.stdout, out
        try:
            code = logdiff.main([a, b, *extra])
        finally:
            sys.stdout = old
        return code, out.getvalue()

    def test_the_same_frames_encoded_otherwise_agree(self):
        a = self.log("a", [("HIBRE_HW/camera", frame("gray8")), ("HIBRE/base/odometry", odometry(1.0)),
                           ("HIBRE/base/status", b"pid 1")])
        b = self.log("b", [("HIBRE/base/odometry", odometry(1.0)), ("HIBRE_HW/camera", frame("png")),
                           ("HIBRE/base/status", b"pid 2")])
        code, text = self.run_diff(a, b)
        self.assertEqual(code, 0, text)
        self.assertIn("the logs agree", text)
        self.assertNotIn("status", text)

    def test_a_differing_pixel_poster_or_message_count_is_reported(self):
        other = bytearray(PIXELS)
        other[5] ^= 1
        a = self.log("a", [("HIBRE_HW/camera", frame("gray8")), ("HIBRE/base/odometry", odometry(1.0))])
        for events, channel in (
                ([("HIBRE_HW/camera", frame("png", bytes(other))), ("HIBRE/base/odometry", odometry(1.0))],
                 "HIBRE_HW/camera"),
                ([("HIBRE_HW/camera", frame("gray8")), ("HIBRE/base/odometry", odometry(1.5))],
                 "HIBRE/base/odometry"),
                ([("HIBRE_HW/camera", frame("gray8"))], "HIBRE/base/odometry")):
            code, text = self.run_diff(a, self.log("b", events))
            self.assertEqual(code, 1, text)
            self.assertIn("DIFFERENT " + channel, text)
            self.assertIn("the logs DIFFER", text)


    def test_a_message_more_at_the_end_is_the_runs_end(self):
        a = self.log("a", [("HIBRE/base/odometry", odometry(1.0))])
        b = self.log("b", [("HIBRE/base/odometry", odometry(1.0)), ("HIBRE/base/odometry", odometry(2.0))])
        self.assertEqual(self.run_diff(a, b)[0], 0)
        code, text = self.run_diff(a, b, "--tail", "0")
        self.assertEqual(code, 1, text)


if __name__ == "__main__":
    unittest.main(verbosity=2)
