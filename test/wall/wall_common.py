"""Shared by the line-task mission tests (fig14, the other layouts, each task
on its own): run a mission of the whole loop (every module its own process)
and check it from summary.json and, independently, from run.lcmlog: the
simulator's ground truth (collisions, clearance, the base's distance to the
walls of the world file) and the servo's `wall` poster (which task ran when,
who drove)."""
import math
import os
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "vs"))
from vs_common import read_log, report, run_reached_safely  # noqa: E402
from vs_common import hibre  # noqa: E402,F401
from hibre import ground_truth_t, servo_state_t, wall_state_t  # noqa: E402

SOURCE = os.environ.get("HIBRE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
# FollowWall's distance counts once settled: at least SETTLE_S after the
# task's first poster, and at least RECOVER_S after the last period in which
# AVOID drove with it (the wall poster's `blending`, with AVOID's weight 1 -
# mu at least DRIVE_SHARE): while AVOID pushes the robot round a post, and
# while the task brings it back, the distance is AVOID's, not the task's.
# Below DRIVE_SHARE AVOID only leans on the task (mu_max = 0.95 leaves it
# 0.05 whenever anything is within its influence distance, e.g. a wall 0.5 m
# beside the robot all along wall-doorway's corridor): the distance is the
# task's, and counts.
SETTLE_S = 8.0
RECOVER_S = 6.0
DRIVE_SHARE = 0.10
# A post in a follow-wall's way: AVOID pushes the robot this far off d* at least.
PUSHED_OFF_M = 0.15


def world_walls(world):
    """The wall faces' segments ((x0, y0), (x1, y1), half thickness) of a world name or path."""
    path = world if world.endswith(".yaml") else os.path.join(SOURCE, "sim", "worlds", world + ".yaml")
    with open(path) as f:
        w = yaml.safe_load(f)
    return [(tuple(x["from"]), tuple(x["to"]), x.get("thickness", 0.1) / 2) for x in w["walls"]]


def distance_to_wall(x, y, walls):
    """From (x, y) to the nearest wall's face (the segment less half its thickness)."""
    best = math.inf
    for (x0, y0), (x1, y1), half in walls:
        dx, dy = x1 - x0, y1 - y0
        t = max(0.0, min(1.0, ((x - x0) * dx + (y - y0) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(x - x0 - t * dx, y - y0 - t * dy) - half)
    return best


class WallRun:
    """The truth and the wall poster of a run."""

    def __init__(self, out_dir):
        self.truth, self.wall = [], []
        self.avoided_while_servoing = False  # GotoObject blended AVOID's q^rep in some period
        for channel, _t, data in read_log(os.path.join(out_dir, "run.lcmlog"),
                                          {"HIBRE_SIM/truth", "HIBRE/servo/wall", "HIBRE/servo/servo"}):
            if channel == "HIBRE_SIM/truth":
                self.truth.append(ground_truth_t.decode(data))
            elif channel == "HIBRE/servo/wall":
                self.wall.append(wall_state_t.decode(data))
            elif servo_state_t.decode(data).blending:
                self.avoided_while_servoing = True

    def spans(self, task):
        """(start, end) sim utime of each run of `task` (FollowWall, TurnCorner) in the wall poster."""
        out, start, last = [], None, None
        for s in self.wall:
            if s.task == task and s.state not in ("done", "failed", "stopped"):
                if start is None:
                    start = s.header.utime
                last = s.header.utime
            elif start is not None:
                out.append((start, s.header.utime))
                start = None
        if start is not None:
            out.append((start, last))
        return out


def assert_in_the_way(test, figures, run):
    """The posts are in the way, from the log: AVOID pushed a follow-wall at
    least PUSHED_OFF_M off d* (a post beside the path only brushes the
    influence distance), and it was active during go-to-object."""
    test.assertGreaterEqual(figures["pushed_off_m"], PUSHED_OFF_M,
                            "no follow-wall was pushed off d*: no post in its way")
    test.assertTrue(run.avoided_while_servoing, "AVOID was never active during go-to-object: no post in its way")


def run_walls(test, name, out, d_stars=(1.0, 1.0), tolerance=0.10, world=None, sequence=None, extra=()):
    """Runs mission `name` (on `world` when given) into `out`; asserts success,
    no collision, a clearance of 0.05 m at least, the task sequence, and the
    base within `tolerance` of its d* (d_stars: one per follow-wall, in order)
    from the nearest wall in every follow-wall once settled, from the summary
    and from the log; returns (figures, the run's WallRun)."""
    args = ["--world", world] if world else []
    summary = run_reached_safely(test, name, out, timeout=290, extra=list(args) + list(extra))
    if sequence:
        test.assertEqual([(t["name"], t["outcome"]) for t in summary["tasks"]],
                         [(n, "done") for n in sequence])

    run = WallRun(out)
    test.assertTrue(run.truth, "no ground truth in the log")
    test.assertFalse(any(t.collision for t in run.truth), "a collision in the ground truth")
    clearance = min(t.min_clearance for t in run.truth)
    test.assertGreaterEqual(clearance, 0.05)
    walls = world_walls(world or summary["world"])
    follows = run.spans("FollowWall")
    test.assertEqual(len(follows), len(d_stars), "FollowWall tasks in the wall poster")
    blended = [s.header.utime for s in run.wall
               if s.blending and 1 - s.mu >= DRIVE_SHARE and s.task == "FollowWall"]
    worst, samples, pushed = 0.0, 0, 0.0
    for (start, end), d_star in zip(follows, d_stars):
        last_blend = None
        bi = 0
        for t in run.truth:
            if not start <= t.utime <= end:
                continue
            while bi < len(blended) and blended[bi] <= t.utime:
                last_blend = blended[bi]
                bi += 1
            error = abs(distance_to_wall(t.x, t.y, walls) - d_star)
            if last_blend is not None and t.utime - last_blend < 0.2e6:
                pushed = max(pushed, error)  # AVOID is driving now
            if t.utime >= start + SETTLE_S * 1e6 and (last_blend is None or
                                                      t.utime - last_blend >= RECOVER_S * 1e6):
                worst = max(worst, error)
                samples += 1
    if follows:
        test.assertGreater(samples, 100, "too little settled wall following to judge")
    test.assertLessEqual(worst, tolerance)
    figures = {"outcome": summary["outcome"], "sim_time_s": summary["sim_time_s"],
               "wall_time_s": summary["wall_time_s"], "real_time_factor": summary.get("real_time_factor"),
               "min_clearance_m": round(clearance, 3), "path_length_m": summary["path_length_m"],
               "follow_walls": len(follows), "turns": len(run.spans("TurnCorner")),
               "wall_distance_worst_error_m": round(worst, 3), "settled_samples": samples,
               "pushed_off_m": round(pushed, 3),
               "blended_periods": sum(1 for s in run.wall if s.blending)}
    report(name + (" --world " + world if world else ""), figures)
    return figures, run
