"""nav-field: fig05's task past a field of small posts, the whole loop as processes:
no collision, a clearance of 0.05 m at least, the target in view in at least
95% of the frames."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from nav_common import run_nav  # noqa: E402


class Nav(unittest.TestCase):
    def test_nav_field(self):
        with tempfile.TemporaryDirectory() as out:
            run_nav(self, "nav-field", out, min_in_view=0.95)


if __name__ == "__main__":
    unittest.main(verbosity=2)
