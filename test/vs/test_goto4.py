"""goto4 (paper, Fig. 15): go to 4 points; the commanded wheel and pan
velocities stay within the robot's speed and acceleration limits all along."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from vs_common import Run, all_in_image, feature_error_px, report, run_mission  # noqa: E402

# libs/robot/presets/hibre2bis.yaml
WHEEL_SPEED_MAX = 6.0   # rad/s
WHEEL_ACCEL_MAX = 10.0  # rad/s^2
PAN_RATE_MAX = 1.2      # rad/s
WHEEL_RADIUS = 0.10


class Goto4(unittest.TestCase):
    def test_reaches_the_goal_within_the_limits(self):
        with tempfile.TemporaryDirectory() as out:
            rc, summary, log = run_mission("goto4", out)
            self.assertIsNotNone(summary, log)
            self.assertEqual(summary["outcome"], "reached", log)
            self.assertTrue(summary["success"], summary)
            self.assertLess(summary["final_feature_error_px"], 3.0)
            self.assertEqual(rc, 0, log)
            self.assertEqual(summary["features_out_of_view_frames"], 0)
            run = Run(out)
            start, end = run.servo_span()
            # Every command the servo published, and the zero that ends the task.
            posters = [s for s in run.servo if start <= s.header.utime <= end]
            commands = [list(s.command) for s in posters]
            self.assertGreater(len(commands), 100)
            self.assertEqual(commands[-1], [0.0, 0.0, 0.0])
            max_wheel = max(max(abs(c[0]), abs(c[1])) for c in commands)
            max_pan = max(abs(c[2]) for c in commands)
            steps = []
            for a, b in zip(posters, posters[1:]):
                dt = (b.header.utime - a.header.utime) * 1e-6
                steps.append(max(abs(b.command[0] - a.command[0]), abs(b.command[1] - a.command[1])) / dt)
            max_accel = max(steps)
            self.assertLessEqual(max_wheel, WHEEL_SPEED_MAX)
            self.assertLessEqual(max_pan, PAN_RATE_MAX)
            self.assertLessEqual(max_accel, WHEEL_ACCEL_MAX)
            # The robot really moved that way (ground truth), within the same limits.
            truth = [t for t in run.truth if start <= t.utime <= end]
            max_v = max(abs(t.v) for t in truth)
            self.assertLessEqual(max_v, WHEEL_SPEED_MAX * WHEEL_RADIUS + 1e-6)
            self.assertGreater(max_v, 0.02)
            frames = run.frame_truths(start, end)
            for t in frames:
                self.assertTrue(all_in_image(t, margin=8))
            final_error = feature_error_px(run.truth_at[max(u for u in run.truth_at if u <= end)])
            self.assertLess(final_error, 2.5)
            report("goto4", {"outcome": summary["outcome"], "final_feature_error_px": summary["final_feature_error_px"], "sim_time_s": summary["sim_time_s"],
                             "wall_time_s": summary["wall_time_s"],
                             "max_wheel_speed_rad_s": round(max_wheel, 3), "max_pan_rate_rad_s": round(max_pan, 3),
                             "max_wheel_accel_rad_s2": round(max_accel, 3), "max_v_m_s": round(max_v, 3),
                             "max_w_rad_s": round(max(abs(t.w) for t in truth), 3),
                             "final_error_px_truth": round(final_error, 2),
                             "initial_error_px": round(feature_error_px(frames[0]), 1),
                             "path_length_m": summary["path_length_m"]})


if __name__ == "__main__":
    unittest.main(verbosity=2)
