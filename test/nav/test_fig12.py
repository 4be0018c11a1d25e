"""fig12 (paper, Fig. 12): fig05's task through several obstacles, every
module of the loop its own process: no collision, a clearance of 0.05 m at
least, the target in view in every frame."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from nav_common import run_nav  # noqa: E402


class Fig12(unittest.TestCase):
    def test_through_the_obstacles_with_the_target_always_in_view(self):
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig12", out, min_in_view=1.0)

    def test_on_the_check_layout(self):
        # The obstacles moved and resized, never tuned on: with pancomp's
        # e = 0 law only the servo's share mu Lambda e (eq. 5's small gains
        # at a large error) recentred the target; it drifted out of the
        # image in 15 s (features_lost at 26 s).
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig12", out, min_in_view=1.0, world="nav_fig12_check")

    def test_on_a_second_check_layout(self):
        # Four obstacles elsewhere, another start, made after the fix above, never tuned on.
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "fig12", out, min_in_view=1.0, world="nav_fig12_check2")


if __name__ == "__main__":
    unittest.main(verbosity=2)
