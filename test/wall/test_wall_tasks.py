"""Each line task on its own in a small world, with AVOID, pancomp and the
blend active, every module its own process (supervisor/missions):
wall-follow (follow-wall for 10 m from 0.25 m off d* and turned toward the
wall, a post beside the path: the distance within 0.10 m of d* once settled)
and wall-turn (turn-corner from 4 m before a wall's end: round it clear of
the corner, heading along the next face, R from it, when the line tracker
holds the next face's line). go-to-object on its own is fig12 (test/nav)."""
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from wall_common import run_walls  # noqa: E402

CORNER = (4.1, 1.0)  # sim/worlds/nav_wall_corner.yaml: the wall's end; its other face is x = 4.1


class WallTasks(unittest.TestCase):
    def test_follow_wall(self):
        with tempfile.TemporaryDirectory() as out:
            f, _ = run_walls(self, "wall-follow", out, d_stars=(1.0,), sequence=["track-wall", "follow-wall"])
            self.assertGreater(f["blended_periods"], 0, "AVOID never active: the post does not test the blend")
            self.assertGreaterEqual(f["path_length_m"], 10.0)

    def test_turn_corner(self):
        with tempfile.TemporaryDirectory() as out:
            f, run = run_walls(self, "wall-turn", out, d_stars=(), sequence=["track-wall", "turn-corner"])
            self.assertEqual(f["turns"], 1)
            closest = min(math.hypot(t.x - CORNER[0], t.y - CORNER[1]) for t in run.truth)
            self.assertGreater(closest, 0.85)  # radius 1 m: clear of the corner
            end = run.truth[-1]
            # At least 0.8 of the quarter turn (then the next line counts), heading along the next face.
            self.assertGreater(end.theta, 0.8 * math.pi / 2 - 0.05)
            self.assertLess(end.theta, math.pi / 2 + 0.2)
            self.assertAlmostEqual(end.x - CORNER[0], 1.0, delta=0.15)  # R from the next face
            self.assertGreater(end.y, CORNER[1] - 0.5)


if __name__ == "__main__":
    unittest.main(verbosity=2)
