"""fig05 (paper, Fig. 5): the task of fig02 under the diagonal Lambda and
eq. 5: it reaches the goal with every dot in the image in every frame."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from vs_common import Run, all_in_image, cog_offset_px, feature_error_px, report, run_mission  # noqa: E402


class Fig05(unittest.TestCase):
    def test_reaches_the_goal_with_all_features_in_view(self):
        with tempfile.TemporaryDirectory() as out:
            rc, summary, log = run_mission("fig05", out)
            self.assertIsNotNone(summary, log)
            self.assertEqual(summary["outcome"], "reached", log)
            self.assertTrue(summary["success"], summary)
            self.assertLess(summary["final_feature_error_px"], 3.0)
            self.assertEqual(rc, 0, log)
            self.assertEqual(summary["features_out_of_view_frames"], 0)
            self.assertEqual(summary["collisions"], 0)

            run = Run(out)
            start, end = run.servo_span()
            frames = run.frame_truths(start, end)
            self.assertGreater(len(frames), 50)
            # In every frame every dot is in the image (with a dot's radius to spare).
            for t in frames:
                self.assertTrue(all_in_image(t, margin=8), f"frame at {t.utime}: {list(t.points_px)}")
            # Same start as fig02: the target begins far from the goal view.
            self.assertGreater(feature_error_px(frames[0]), 150)
            final_error = feature_error_px(run.truth_at[max(u for u in run.truth_at if u <= end)])
            self.assertLess(final_error, 2.5)
            self.assertEqual(run.servo[-1].state, "done")
            report("fig05", {"outcome": summary["outcome"], "final_feature_error_px": summary["final_feature_error_px"], "sim_time_s": summary["sim_time_s"],
                             "wall_time_s": summary["wall_time_s"],
                             "go_to_object_s": [t["sim_time_s"] for t in summary["tasks"] if t["name"] == "go-to-object"],
                             "frames": len(frames), "initial_error_px": round(feature_error_px(frames[0]), 1),
                             "final_error_px_truth": round(final_error, 2),
                             "max_error_px": round(max(feature_error_px(t) for t in frames), 1),
                             "max_cog_offset_px": round(max(cog_offset_px(t) for t in frames), 1),
                             "features_out_of_view_frames": summary["features_out_of_view_frames"],
                             "path_length_m": summary["path_length_m"]})


if __name__ == "__main__":
    unittest.main(verbosity=2)
