"""fig04 (paper, Fig. 4): the diagonal Lambda keeps the target's centre of
gravity near the image centre during a task that moves the camera sideways."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from vs_common import Run, all_in_image, cog_offset_px, feature_error_px, report, run_mission  # noqa: E402

COG_BOUND_PX = 30  # 5 % of the image width
HERE = os.path.dirname(os.path.abspath(__file__))
MISSIONS = os.path.join(HERE, "..", "..", "supervisor", "missions")


def scalar_variant(out):
    """fig04 with a scalar gain (eq. 5 on |e|_max) instead of Lambda: the contrast."""
    with open(os.path.join(MISSIONS, "fig04.yaml")) as f:
        text = f.read()
    diagonal = ("      gain_shape: diagonal\n"
                "      gain_u: {kind: exponential, beta: 2.0, gamma: 10.0, delta: 0.05}\n"
                "      gain_v: {kind: exponential, beta: 0.5, gamma: 10.0, delta: 0.1}\n")
    assert diagonal in text, "fig04.yaml changed: update this test"
    text = text.replace(diagonal, "      gain_shape: scalar\n"
                                  "      gain: {kind: exponential, beta: 0.9, gamma: 10.0, delta: 0.1}\n")
    text = text.replace("world: vs_fig04", "world: " + os.path.join(HERE, "..", "..", "sim", "worlds", "vs_fig04.yaml"))
    path = os.path.join(out, "fig04-scalar.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


class Fig04(unittest.TestCase):
    def test_centre_of_gravity_stays_near_the_image_centre(self):
        with tempfile.TemporaryDirectory() as out:
            rc, summary, log = run_mission("fig04", out)
            self.assertIsNotNone(summary, log)
            self.assertEqual(summary["outcome"], "reached", log)
            self.assertTrue(summary["success"], summary)
            self.assertLess(summary["final_feature_error_px"], 3.0)
            self.assertEqual(rc, 0, log)
            run = Run(out)
            start, end = run.servo_span()
            frames = run.frame_truths(start, end)
            self.assertGreater(len(frames), 30)
            offsets = [cog_offset_px(t) for t in frames]
            for t, off in zip(frames, offsets):
                self.assertLess(off, COG_BOUND_PX, f"frame at {t.utime}")
                self.assertTrue(all_in_image(t, margin=8))
            # The task is a large sideways move: the robot starts 2.2 m to the
            # target's left and ends in front of it.
            first, last = run.truth_at[min(run.truth_at)], frames[-1]
            self.assertGreater(abs(first.y - last.y), 1.5)
            final_error = feature_error_px(run.truth_at[max(u for u in run.truth_at if u <= end)])
            self.assertLess(final_error, 2.5)
            # The same task under a scalar gain lets the target drift off the centre.
            rc2, summary2, log2 = run_mission(scalar_variant(out), os.path.join(out, "scalar"))
            self.assertEqual(summary2["outcome"], "reached", log2)
            scalar = Run(os.path.join(out, "scalar"))
            s_start, s_end = scalar.servo_span()
            scalar_offsets = [cog_offset_px(t) for t in scalar.frame_truths(s_start, s_end)]
            self.assertGreater(max(scalar_offsets), 1.5 * max(offsets))
            report("fig04", {"scalar_max_cog_offset_px": round(max(scalar_offsets), 1),
                             "scalar_mean_cog_offset_px": round(sum(scalar_offsets) / len(scalar_offsets), 1)})
            report("fig04", {"outcome": summary["outcome"], "final_feature_error_px": summary["final_feature_error_px"], "sim_time_s": summary["sim_time_s"],
                             "frames": len(frames), "max_cog_offset_px": round(max(offsets), 1),
                             "mean_cog_offset_px": round(sum(offsets) / len(offsets), 1),
                             "final_error_px_truth": round(final_error, 2),
                             "max_error_px": round(max(feature_error_px(t) for t in frames), 1),
                             "lateral_move_m": round(abs(first.y - last.y), 2)})


if __name__ == "__main__":
    unittest.main(verbosity=2)
