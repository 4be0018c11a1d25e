"""fig13 (paper, Fig. 13): fig05's task past a nonconvex obstacle (a U), every
module of the loop its own process: no collision, a clearance of 0.05 m at
least, the target in view in every frame."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from nav_common import run_nav  # noqa: E402


class Fig13(unittest.TestCase):
    def test_past_the_nonconvex_obstacle_without_a_trap(self):
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig13", out, min_in_view=1.0)

    def test_on_the_moved_layout(self):
        # The U moved (0.4, 0.3) m, never tuned on: the blend ends near the
        # goal with the base going straight and q_vs asking for a fast turn;
        # a pan that turned for it at once, before the wheels did, swept the
        # target 55 px in a frame and the tracker lost it (features_lost).
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig13", out, min_in_view=1.0, world="nav_fig13_moved")

    def test_on_the_check_layout(self):
        # The U lower and deeper, the start elsewhere, never tuned on: a trap
        # declared in the open (the servo driving slowly, AVOID inactive) was
        # counted, so the first follow at the U's arm took the other side, a
        # U-turn into the U's mouth, and the robot wedged there (timeout).
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig13", out, min_in_view=1.0, world="nav_fig13_check")

    def test_on_a_second_check_layout(self):
        # The U moved and reshaped again, made after the fix above, never tuned on.
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig13", out, min_in_view=1.0, world="nav_fig13_check2")


if __name__ == "__main__":
    unittest.main(verbosity=2)
