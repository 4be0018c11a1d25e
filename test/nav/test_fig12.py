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


if __name__ == "__main__":
    unittest.main(verbosity=2)
