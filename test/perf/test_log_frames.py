"""Issue 13, log size: a lockstep fig05 run logs its camera frames as PNG
(image_t.format), lossless, under 0.5 MB per simulated second; the log filter
(--log-exclude, --log-decimate) leaves channels out or decimates them; every
module's peak resident size is in summary.json; the Python tools' one
decoder reads every frame; lcm-logplayer plays the log into a tracker that
tracks the target from the PNG frames."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "replay"))
sys.path.insert(0, os.path.join(HERE, ".."))
import replay_common as rc  # noqa: E402

rc.in_venv()
import hibre_proc as hp  # noqa: E402
from hibre_tools import image  # noqa: E402

OUT = tempfile.mkdtemp(prefix="hibre-log-frames-")
RUN = os.path.join(OUT, "run")
LOG = os.path.join(RUN, "run.lcmlog")


def setUpModule():
    r = subprocess.run([os.path.join(rc.BIN, "hibre-supervisor"), "run", "fig05", "--out", RUN,
                        "--no-progress", "--dead-after", "5",
                        "--log-exclude", "HIBRE/.*/status", "--log-decimate", "HIBRE_SIM/truth=10"],
                       capture_output=True, text=True, timeout=280)
    assert r.returncode == 0, r.stdout + r.stderr


def tearDownModule():
    shutil.rmtree(OUT, ignore_errors=True)


def summary():
    with open(os.path.join(RUN, "summary.json")) as f:
        return json.load(f)


class LogFrames(unittest.TestCase):
    def test_frames_are_png_and_decode_to_the_camera_size(self):
        types = rc.decoder()
        frames = [types.decode(e.data) for e in rc.events(LOG) if e.channel == "HIBRE_HW/camera"]
        self.assertGreater(len(frames), 350)
        for f in frames:
            self.assertEqual(f.format, "png")
            self.assertEqual(len(image.gray_pixels(f)), 640 * 480)
        # A frame cut short, or of a format nobody knows, is an error that says so.
        f = frames[0]
        f.data = f.data[: len(f.data) // 2]
        f.size = len(f.data)
        with self.assertRaisesRegex(image.FrameError, "damaged PNG"):
            image.gray_pixels(f)
        f.format = "jpeg"
        with self.assertRaisesRegex(image.FrameError, "unknown frame format 'jpeg'"):
            image.gray_pixels(f)

    def test_the_log_is_under_half_a_megabyte_per_simulated_second(self):
        s = summary()
        self.assertEqual(s["log"]["bytes"], os.path.getsize(LOG))
        self.assertLess(s["log"]["bytes_per_sim_s"], 500000)

    def test_channels_left_out_and_decimated(self):
        s = summary()
        counts = {}
        for e in rc.events(LOG):
            counts[e.channel] = counts.get(e.channel, 0) + 1
        self.assertFalse([c for c in counts if c.endswith("/status")])
        dropped = s["log"]["filter"]["dropped"]
        self.assertGreater(dropped["HIBRE/base/status"], 0)
        truth = counts["HIBRE_SIM/truth"]
        self.assertEqual(truth, math.ceil((truth + dropped["HIBRE_SIM/truth"]) / 10))
        self.assertEqual(s["log"]["channels"]["HIBRE_SIM/truth"], truth)
        self.assertEqual(s["log"]["filter"]["decimate"], {"HIBRE_SIM/truth": 10})

    def test_every_module_has_its_peak_resident_size(self):
        mods = summary()["modules"]
        self.assertEqual({m["name"] for m in mods}, {"sim", "base", "tracker", "servo"})
        for m in mods:
            self.assertGreater(m["peak_rss_mb"], 1, m)
            self.assertLess(m["peak_rss_mb"], 200, m)

    def test_lcm_logplayer_plays_the_png_frames_into_a_working_tracker(self):
        with hp.ModuleProcess("hibre-tracker") as tracker:
            tracker.wait_ready()
            track = hp.cli_bg("call", "tracker", "Track", '{"n_dots": 4, "threshold": 0, "timeout_s": 60}',
                              "--timeout", "90")
            watch = hp.cli_bg("watch", "HIBRE/tracker/features", "-n", "10", "--timeout", "90")
            # Played 2x faster than the run: the tracker (wall clock, 50 Hz) takes the newest frame.
            player = subprocess.run(["lcm-logplayer", "-s", "2", "-e", "HIBRE_HW/camera", LOG],
                                    capture_output=True, text=True, timeout=120)
            self.assertEqual(player.returncode, 0, player.stderr)
            out, err = watch.communicate(timeout=90)
            self.assertEqual(watch.returncode, 0, err)
            done, err = track.communicate(timeout=90)
            self.assertEqual(track.returncode, 0, done + err)
        features = [json.loads(l)["value"] for l in out.splitlines()]
        tracking = [f for f in features if f["state"] == "tracking"]
        self.assertGreaterEqual(len(tracking), 5)
        self.assertEqual(tracking[-1]["bad_frames"], 0)
        self.assertTrue(all(p["valid"] for p in tracking[-1]["points"]))


if __name__ == "__main__":
    unittest.main()
