"""Shared by the obstacle-avoidance mission tests (fig12, fig13, nav-*): run a
mission of the whole loop (sim, base, sick, tracker, avoid, pancomp, servo,
each its own process) and check it from summary.json and, independently,
from run.lcmlog: the simulator's ground truth (collisions, clearance, the
dots in every camera frame) and the servo's poster (who drove: mu, q_vs,
q^rep)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "vs"))
from vs_common import Run, all_in_image, feature_error_px, read_log, report, run_mission, run_reached_safely  # noqa: E402,F401
from vs_common import hibre  # noqa: E402


WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "sim", "worlds")


def run_nav(test, name, out, min_in_view, world=None):
    """Runs mission `name` into `out` (on sim/worlds/WORLD.yaml if given);
    asserts no collision, a clearance of at least 0.05 m and the target in
    view in at least `min_in_view` of the frames, from the summary and from
    the log; returns (summary, run, figures)."""
    extra = ("--world", os.path.join(WORLDS, world + ".yaml")) if world else ()
    summary = run_reached_safely(test, name, out, timeout=290, extra=extra)

    run = Run(out)
    test.assertTrue(run.truth, "no ground truth in the log")
    test.assertFalse(any(t.collision for t in run.truth), "a collision in the ground truth")
    clearance = min(t.min_clearance for t in run.truth)
    test.assertGreaterEqual(clearance, 0.05)
    start, end = run.servo_span()
    frames = run.frame_truths(start, end)
    test.assertGreater(len(frames), 50)
    in_view = sum(1 for t in frames if all_in_image(t)) / len(frames)
    test.assertGreaterEqual(in_view, min_in_view)
    final = feature_error_px(run.truth_at[max(u for u in run.truth_at if u <= end)])
    test.assertLess(final, 3.0)
    # The avoidance drove part of the way: the blend was used, with mu < 1.
    blended = [s for s in run.servoing() if s.blending]
    test.assertTrue(blended, "AVOID was never active: the layout does not test the avoidance")
    test.assertTrue(all(0 < s.mu < 1 for s in blended))
    # Eq. 11 as logged: the command is the blend (before the soft start's ramp, after it: equal).
    for s in blended:
        if s.elapsed_s > 2:
            for j in range(3):
                want = s.mu * s.q_vs[j] + (1 - s.mu) * s.q_rep[j] if j < 2 else None
                if want is not None:
                    test.assertAlmostEqual(s.command[j], want, places=9)
    figures = {"outcome": summary["outcome"], "sim_time_s": summary["sim_time_s"],
               "wall_time_s": summary["wall_time_s"], "min_clearance_m": round(clearance, 3),
               "frames": len(frames), "in_view_fraction": round(in_view, 4),
               "final_error_px_truth": round(final, 2), "blended_periods": len(blended),
               "servo_periods": len(run.servoing()),
               "min_mu": round(min(s.mu for s in blended), 3),
               "path_length_m": summary["path_length_m"]}
    report(f"{name} on {world}" if world else name, figures)
    return summary, run, figures
