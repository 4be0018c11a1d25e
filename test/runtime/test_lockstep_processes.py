"""Two example modules as processes in lockstep: the same run twice gives the
same poster sequence, although the processes race for every tick."""
import json
import time
import unittest

from hibre_proc import ModuleProcess, cli, cli_bg

TICKS = 80


def one_run():
    a = ModuleProcess("hibre-example", "--name", "a", "--clock", "sim", name="a")
    b = ModuleProcess("hibre-example", "--name", "b", "--clock", "sim",
                      "--remap", "upstream=HIBRE/a/state", name="b")
    try:
        a.wait_ready()
        b.wait_ready()
        # Accepted before the first tick, so it starts at a known time.
        mover = cli_bg("call", "a", "MoveTo", '{"target": 0.4, "speed": 1.0}', "--timeout", "30",
                       "--client", "test")
        deadline = time.time() + 10
        while time.time() < deadline:
            st = json.loads(cli("status", "--once", "--json", "--wait", "0.3").stdout or "[]")
            if any(x["module"] == "a" and x["activities"] for x in st):
                break
        watch = cli_bg("watch", "HIBRE/b/state", "-n", str(TICKS), "--timeout", "60")
        assert "listening" in watch.stderr.readline()  # subscribed: no poster can be missed
        clock = cli("clock", "--modules", "a,b", "--dt", "0.01", "--ticks", str(TICKS))
        assert clock.returncode == 0, clock.stderr
        out, err = watch.communicate(timeout=70)
        assert watch.returncode == 0, err
        mover.communicate(timeout=30)
        rows = []
        for line in out.splitlines():
            v = json.loads(line)["value"]
            rows.append((v["header"]["sequence"], v["header"]["utime"], v["upstream_sequence"],
                         v["upstream_position"]))
        return rows, mover.returncode
    finally:
        for m in (a, b):
            m.stop()
            m.proc.stdout.close()


class LockstepIsRepeatable(unittest.TestCase):
    def test_same_poster_sequence_on_every_run(self):
        first, done1 = one_run()
        second, done2 = one_run()
        self.assertEqual(len(first), TICKS)
        self.assertEqual(first, second)
        self.assertEqual((done1, done2), (0, 0))
        # b saw a move: 0.4 m at 1 m/s in 10 ms periods. b's poster of tick 11
        # shows a's poster of tick 10 (one tick of latency), which a published
        # before its activity's 10th step: 9 steps of 0.01 m.
        positions = [r[3] for r in first]
        self.assertAlmostEqual(positions[10], 0.09, places=9)
        self.assertAlmostEqual(positions[-1], 0.4, places=9)
        self.assertEqual([r[1] for r in first], [10000 * (i + 1) for i in range(TICKS)])


if __name__ == "__main__":
    unittest.main(verbosity=2)
