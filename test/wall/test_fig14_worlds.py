"""fig14 unchanged on --world variants of its layout (sim/worlds/nav_fig14_long
and nav_fig14_short: both legs of the L longer or shorter, the posts moved;
nav_fig14_moved: the same L, the posts elsewhere, the first in turn-corner's
approach): the posts in the way (AVOID active during go-to-object),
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
            _f, run = run_walls(self, "fig14", out, world="nav_fig14_long", sequence=SEQUENCE)
            self.assertTrue(run.avoided_while_servoing, "AVOID was never active during go-to-object")

    def test_shorter_legs_posts_moved(self):
        with tempfile.TemporaryDirectory() as out:
            _f, run = run_walls(self, "fig14", out, world="nav_fig14_short", sequence=SEQUENCE)
            self.assertTrue(run.avoided_while_servoing, "AVOID was never active during go-to-object")

    def test_same_l_posts_moved(self):
        with tempfile.TemporaryDirectory() as out:
            _f, run = run_walls(self, "fig14", out, world="nav_fig14_moved", sequence=SEQUENCE)
            self.assertTrue(run.avoided_while_servoing, "AVOID was never active during go-to-object")


if __name__ == "__main__":
    unittest.main(verbosity=2)
