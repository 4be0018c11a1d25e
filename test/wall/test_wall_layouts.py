"""The Fig. 14 tasks on other layouts (supervisor/missions): wall-uturn (half
a turn round a partition's free end, the wall on the left) and wall-doorway
(out of a room through a 1.6 m doorway into a corridor, the wall on the
right, d* 0.8 m in the corridor), each also unchanged on a --world variant
(nav_wall_uturn_long: the U 2 m longer; nav_wall_doorway_moved: the doorway
1.5 m further on and 0.4 m wider; the posts moved): success, no collision, a
clearance of 0.05 m at least, the task sequence, the wall distance within
0.10 m of d* once settled."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from wall_common import run_walls  # noqa: E402
from test_fig14 import SEQUENCE  # noqa: E402


class WallLayouts(unittest.TestCase):
    def test_u_turn_round_a_partition(self):
        with tempfile.TemporaryDirectory() as out:
            run_walls(self, "wall-uturn", out, sequence=SEQUENCE)

    def test_through_a_doorway_wall_on_the_right(self):
        with tempfile.TemporaryDirectory() as out:
            run_walls(self, "wall-doorway", out, d_stars=(1.0, 0.8), sequence=SEQUENCE)

    def test_longer_u(self):
        with tempfile.TemporaryDirectory() as out:
            run_walls(self, "wall-uturn", out, world="nav_wall_uturn_long", sequence=SEQUENCE)

    def test_doorway_moved_and_wider(self):
        with tempfile.TemporaryDirectory() as out:
            run_walls(self, "wall-doorway", out, world="nav_wall_doorway_moved", d_stars=(1.0, 0.8),
                      sequence=SEQUENCE)


if __name__ == "__main__":
    unittest.main(verbosity=2)
