"""hibre video on a fresh drive-square run: an MP4 with one frame per camera
frame at the logged rate times --speed; a log cut short gives the video up to
the cut."""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()

OUT = tempfile.mkdtemp(prefix="hibre-video-")
LOG = os.path.join(OUT, "run.lcmlog")


def setUpModule():
    r = rc.run_mission("drive-square", OUT)
    assert r.returncode == 0, r.stdout + r.stderr


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


def probe(path):
    r = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                        "-show_entries", "stream=nb_read_frames,avg_frame_rate,codec_name,width,height",
                        "-of", "json", path], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["streams"][0]


def camera_frames(path):
    return sum(1 for e in rc.events(path) if e.channel == "HIBRE_HW/camera")


class Video(unittest.TestCase):
    def test_one_video_frame_per_camera_frame_at_the_logged_rate_times_speed(self):
        mp4 = os.path.join(OUT, "square.mp4")
        r = rc.hibre("video", LOG, "--out", mp4, "--speed", "2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        s = probe(mp4)
        frames = camera_frames(LOG)
        # 30 s at 10 frames/s; the run's end (the supervisor's stop) may come a step later.
        self.assertIn(frames, (300, 301))
        self.assertEqual(int(s["nb_read_frames"]), frames)
        self.assertEqual(s["codec_name"], "h264")
        num, den = (int(x) for x in s["avg_frame_rate"].split("/"))
        self.assertAlmostEqual(num / den, 20.0, delta=0.5)  # the camera's 10 frames/s, twice as fast
        self.assertIn(f"{mp4}: {frames} frames at 20.0 frames/s", r.stdout)

    def test_a_cut_log_gives_the_video_up_to_the_cut(self):
        cut = os.path.join(OUT, "cut.lcmlog")
        with open(LOG, "rb") as src, open(cut, "wb") as dst:
            dst.write(src.read(os.path.getsize(LOG) // 8 + 12345))
        mp4 = os.path.join(OUT, "cut.mp4")
        r = rc.hibre("video", cut, "--out", mp4, "--speed", "4")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertRegex(r.stderr, r"the log is cut inside an event")
        self.assertEqual(int(probe(mp4)["nb_read_frames"]), camera_frames(cut))

    def test_bad_arguments_are_clear(self):
        r = rc.hibre("video", LOG, "--speed", "0")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--speed must be > 0", r.stderr)
        empty = os.path.join(OUT, "empty.lcmlog")
        open(empty, "wb").close()
        r = rc.hibre("video", empty)
        self.assertNotEqual(r.returncode, 0)
        self.assertRegex(r.stderr, re.escape(empty) + r": no ground truth")
        self.assertNotIn("Traceback", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
