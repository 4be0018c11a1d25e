"""fig14 (paper, Fig. 14): follow-wall until the corner, turn-corner,
follow-wall, go-to-object, with posts in the way, every module of the loop
its own process: success, no collision, a clearance of 0.05 m at least, the
task sequence, the base within 0.10 m of d* = 1 m from the wall in both
follow-walls once settled (the truth against the world's walls; settled:
8 s into the task and 6 s after AVOID last drove, wall_common.py), and the
posts really in the way: AVOID pushed the first follow-wall off d* and was
active during go-to-object (from the log)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from wall_common import assert_in_the_way, run_walls  # noqa: E402

SEQUENCE = ["track-wall", "follow-wall", "turn-corner", "follow-wall-2", "track-target", "go-to-object"]


class Fig14(unittest.TestCase):
    def test_follow_turn_follow_then_the_target(self):
        with tempfile.TemporaryDirectory() as out:
            f, run = run_walls(self, "fig14", out, sequence=SEQUENCE)
            self.assertEqual(f["turns"], 1)
            assert_in_the_way(self, f, run)


if __name__ == "__main__":
    unittest.main(verbosity=2)
