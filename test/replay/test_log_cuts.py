"""The log reader (tools/py/hibre_tools/logio.py) on a log cut at every byte
of its last events: inside the sync word, the header's lengths, the channel
or the payload, a cut is reported as a cut (never as damage) at the last
sound event, and every event before it is read. A random cut in
test_replay_fig05 once fell 9 bytes into a header and was called damage."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()
import lcm  # noqa: E402
from hibre_tools import logio  # noqa: E402


class Cuts(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="hibre-log-cuts-")
        self.path = os.path.join(self.dir, "whole.lcmlog")
        log = lcm.EventLog(self.path, "w", overwrite=True)
        self.starts = []
        for i in range(6):
            self.starts.append(log.tell())
            log.write_event(1000 * i, f"HIBRE/test/{i}", bytes(range(i * 7 % 256)) + b"x")
        log.close()
        self.size = os.path.getsize(self.path)

    def read(self, cut_at):
        cut = os.path.join(self.dir, "cut.lcmlog")
        with open(self.path, "rb") as src, open(cut, "wb") as dst:
            dst.write(src.read(cut_at))
        warnings = []
        log = logio.Log(cut, warn=warnings.append)
        channels = [e.channel for e in log]
        return channels, warnings

    def test_a_cut_anywhere_in_the_last_two_events_is_a_cut(self):
        for cut_at in (c for c in range(self.starts[4] + 1, self.size) if c != self.starts[5]):
            whole = 4 if cut_at < self.starts[5] else 5
            channels, warnings = self.read(cut_at)
            self.assertEqual(channels, [f"HIBRE/test/{i}" for i in range(whole)], cut_at)
            self.assertEqual(len(warnings), 1, (cut_at, warnings))
            self.assertIn(f"byte {self.starts[whole]} of {cut_at}: the log is cut inside an event",
                          warnings[0])

    def test_a_cut_between_events_is_no_damage(self):
        for whole, cut_at in enumerate(self.starts[1:] + [self.size], start=1):
            channels, warnings = self.read(cut_at)
            self.assertEqual(len(channels), whole)
            self.assertEqual(warnings, [], cut_at)

    def test_garbage_at_the_end_is_damage_not_a_cut(self):
        with open(self.path, "ab") as f:
            f.write(b"\x00\x01not a header")
        channels, warnings = self.read(self.size + 14)
        self.assertEqual(len(channels), 6)
        self.assertIn("damaged to the end", warnings[0])


if __name__ == "__main__":
    unittest.main(verbosity=2)
