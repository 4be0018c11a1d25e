"""fig14 unchanged on --world variants of its layout (sim/worlds/nav_fig14_long
and nav_fig14_short: both legs of the L longer or shorter, the posts moved):
success, no collision, a clearance of 0.05 m at least, the task sequence,
the wall distance within 0.10 m of d* once settled."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from wall_common import run_walls  # noqa: E402
from test_fig14 import SEQUENCE  # noqa: E402


class Fig14Worlds(unittest.TestCase):
    def test_longer_legs_posts_moved(self):
        with tempfile.TemporaryDirectory() as out:
            run_walls(self, "fig14", out, world="nav_fig14_long", sequence=SEQUENCE)

    def test_shorter_legs_posts_moved(self):
        with tempfile.TemporaryDirectory() as out:
            run_walls(self, "fig14", out, world="nav_fig14_short", sequence=SEQUENCE)


if __name__ == "__main__":
    unittest.main(verbosity=2)
