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


if __name__ == "__main__":
    unittest.main(verbosity=2)
