"""fig02 (paper, Fig. 2): L from s* and z*, a constant scalar gain: the
features leave the image and the mission ends with features_lost."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from vs_common import Run, U0, WIDTH, all_in_image, points, report, run_mission  # noqa: E402


class Fig02(unittest.TestCase):
    def test_features_leave_the_image(self):
        with tempfile.TemporaryDirectory() as out:
            rc, summary, log = run_mission("fig02", out)
            self.assertIsNotNone(summary, log)
            self.assertEqual(summary["outcome"], "features_lost", log)
            self.assertTrue(summary["success"], summary)
            self.assertEqual(rc, 0, log)
            self.assertEqual(summary["collisions"], 0)
            tasks = {t["name"]: t["outcome"] for t in summary["tasks"]}
            self.assertEqual(tasks.get("track-target"), "done", summary["tasks"])
            self.assertEqual(tasks.get("go-to-object"), "features_lost", summary["tasks"])

            run = Run(out)
            start, end = run.servo_span()
            self.assertIsNotNone(start)
            frames = run.frame_truths(start, end + 200000)
            self.assertGreater(len(frames), 1)
            # The target starts well inside the image, to the right of its centre...
            first = frames[0]
            self.assertTrue(all_in_image(first, margin=20))
            first_u = max(u for u, _ in points(first))
            # ... and is pushed out of it through the right edge (the tracker
            # loses a dot at the border, a dot radius before it is fully out).
            last = frames[-1]
            last_u = max(u for u, _ in points(last))
            self.assertGreater(last_u, WIDTH - 1 - 15)
            self.assertGreater(last_u, first_u + 100)
            final = run.servo[-1]
            self.assertEqual(final.state, "failed")
            self.assertIn("out_of_image", final.message)  # lost because it left the image
            self.assertEqual(list(final.command), [0.0, 0.0, 0.0])
            report("fig02", {"outcome": summary["outcome"], "sim_time_s": summary["sim_time_s"],
                             "servo_frames": len(frames), "first_max_u_px": round(first_u, 1),
                             "last_max_u_px": round(last_u, 1),
                             "features_out_of_view_frames": summary["features_out_of_view_frames"],
                             "servo_message": final.message})


if __name__ == "__main__":
    unittest.main(verbosity=2)
