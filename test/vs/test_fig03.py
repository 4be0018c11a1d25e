"""fig03-linear and fig03-exp (paper, Fig. 3): the same task with a linear and
an exponential (eq. 5) scalar schedule: both reach the goal; the linear one
moves more at the start (and converges sooner)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from vs_common import Run, all_in_image, feature_error_px, path_length, report, run_mission  # noqa: E402


def one(name, out):
    rc, summary, log = run_mission(name, out)
    assert summary is not None, log
    run = Run(out)
    start, end = run.servo_span()
    truth = [t for t in run.truth if start <= t.utime <= end]
    early = [t for t in truth if t.utime <= start + 5000000]  # the first 5 s of the task
    last = truth[-1]
    servo_s = [t["sim_time_s"] for t in summary["tasks"] if t["name"] == "go-to-object"]
    return {
        "rc": rc, "summary": summary, "log": log, "frames": run.frame_truths(start, end),
        "early_path_m": path_length(early), "path_m": path_length(truth),
        "final_error_px": feature_error_px(last), "go_to_object_s": servo_s[0] if servo_s else None,
        "first_lambda": run.servoing()[0].lambdas[0],
    }


class Fig03(unittest.TestCase):
    def test_both_reach_the_goal_and_linear_moves_more_at_the_start(self):
        with tempfile.TemporaryDirectory() as out:
            lin = one("fig03-linear", os.path.join(out, "linear"))
            exp = one("fig03-exp", os.path.join(out, "exp"))
        for name, r in (("linear", lin), ("exp", exp)):
            s = r["summary"]
            self.assertEqual(s["outcome"], "reached", f"{name}: {r['log']}")
            self.assertTrue(s["success"], s)
            self.assertEqual(r["rc"], 0)
            self.assertEqual(s["features_out_of_view_frames"], 0)
            self.assertLess(s["final_feature_error_px"], 3.0)
            self.assertLess(r["final_error_px"], 2.5, name)
            for t in r["frames"]:
                self.assertTrue(all_in_image(t, margin=8), f"{name}: frame at {t.utime}")
            report(f"fig03-{name}", {k: (round(v, 3) if isinstance(v, float) else v) for k, v in r.items()
                                     if k not in ("summary", "log", "frames")})
        # Same task: the paths are alike; the linear schedule starts with the larger
        # gain, moves more in the first seconds and is at the goal sooner.
        self.assertGreater(lin["first_lambda"], 1.5 * exp["first_lambda"])
        self.assertGreater(lin["early_path_m"], 1.5 * exp["early_path_m"])
        self.assertLess(lin["go_to_object_s"], exp["go_to_object_s"])
        self.assertLess(abs(lin["path_m"] - exp["path_m"]), 0.15 * exp["path_m"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
