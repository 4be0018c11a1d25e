"""The pure part of replay --verify (tools/py/hibre_tools/verify_core.py) on
hand-made events: where inputs are fed, which outputs belong to which tick,
and what the comparison reports or forgives."""
import os
import sys
import unittest
from types import SimpleNamespace

sys.path.insert(0, os.path.dirname(__file__))
import replay_common as rc  # noqa: E402

rc.in_venv()
from hibre_tools import verify_core as vc  # noqa: E402

T = rc.decoder()


def msg(name, **fields):
    m = T[name]()
    for k, v in fields.items():
        setattr(m, k, v)
    return m


def tick(n, due=("base", "sick")):
    m = msg("clock_tick_t", tick=n, utime=n * 5000, due=list(due), n_due=len(due))
    return SimpleNamespace(channel=vc.TICK, data=m.encode())


def ack(n, module):
    return SimpleNamespace(channel=vc.ACK, data=msg("tick_ack_t", tick=n, module=module).encode())


def odometry(seq, utime, x):
    m = msg("odometry_t", x=x, command_source="input")
    m.header.sequence, m.header.utime, m.header.source = seq, utime, "base"
    return SimpleNamespace(channel="HIBRE/base/odometry", data=m.encode())


def status(utime, pid=1, cycles=1, seq=0):
    m = msg("module_status_t", module="base", pid=pid, clock="sim", cycles=cycles)
    m.header.sequence, m.header.utime, m.header.source = seq, utime, "base"
    return SimpleNamespace(channel="HIBRE/base/status", data=m.encode())


def encoders(utime):
    return SimpleNamespace(channel="HIBRE_HW/encoders", data=msg("hw_encoders_t", utime=utime).encode())


INPUTS, OUTPUTS = {"HIBRE_HW/encoders", "HIBRE/base/request"}, {"HIBRE/base/odometry", "HIBRE/base/status"}


def plan(events):
    return vc.make_plan(events, T, "base", INPUTS, OUTPUTS)


class MakePlan(unittest.TestCase):
    def test_inputs_between_two_ticks_are_fed_before_the_second(self):
        p = plan([encoders(0), tick(1), odometry(0, 5000, 1.0), ack(1, "base"), encoders(5000),
                  tick(1), tick(2), ack(2, "sick"), status(10000), ack(2, "base"), encoders(10000)])
        self.assertEqual([s.tick for s in p.steps], [1, 2])  # the resent tick 1 is skipped
        self.assertEqual([len(s.feed) for s in p.steps], [1, 1])
        self.assertEqual(len(p.trailing), 1)
        self.assertEqual([(o.tick, o.in_tick, o.channel) for o in p.expected],
                         [(1, True, "HIBRE/base/odometry"), (2, True, "HIBRE/base/status")])
        self.assertEqual(p.last_acked, 2)

    def test_what_follows_a_tick_that_does_not_name_the_module_is_not_in_it(self):
        # base is not due at tick 2 (its period has not come): it neither
        # steps nor acknowledges, and its status of the wall clock is not
        # of the tick; at tick 3 it is due again.
        p = plan([tick(1), odometry(0, 5000, 1.0), ack(1, "base"), tick(2, due=("sick",)),
                  status(10000), ack(2, "sick"), tick(3), odometry(1, 15000, 1.0), ack(3, "base")])
        self.assertEqual([s.tick for s in p.steps], [1, 2, 3])
        self.assertEqual([(o.tick, o.in_tick, o.channel) for o in p.expected],
                         [(1, True, "HIBRE/base/odometry"), (2, False, "HIBRE/base/status"),
                          (3, True, "HIBRE/base/odometry")])
        self.assertEqual(p.last_acked, 3)

    def test_channels_follow_the_instance_name(self):
        inputs, outputs = vc.channels_of({"module": "base", "inputs": [{"channel": "HIBRE_HW/encoders"}],
                                          "outputs": [{"channel": "HIBRE_HW/motors"}],
                                          "posters": [{"channel": "HIBRE/base/odometry"}]}, "base2")
        self.assertEqual(inputs, {"HIBRE_HW/encoders", "HIBRE/base2/request"})
        self.assertEqual(outputs, {"HIBRE_HW/motors", "HIBRE/base2/odometry", "HIBRE/base2/reply"})


def outs(*items):
    return [vc.Output(t, True, e.channel, e.data, t * 5000) for t, e in items]


class Compare(unittest.TestCase):
    def test_identical_outputs(self):
        a = outs((1, odometry(0, 5000, 1.0)), (2, status(10000)))
        self.assertIsNone(vc.compare(a, list(a), T.decode, "base"))

    def test_a_differing_field_is_reported_with_its_tick(self):
        d = vc.compare(outs((1, odometry(0, 5000, 1.0)), (3, odometry(1, 15000, 2.0))),
                       outs((1, odometry(0, 5000, 1.0)), (3, odometry(1, 15000, 2.5))), T.decode, "base")
        self.assertEqual((d.channel, d.tick, d.field, d.logged, d.replayed),
                         ("HIBRE/base/odometry", 3, "x", 2.0, 2.5))
        self.assertEqual(str(d), "differs: HIBRE/base/odometry at tick 3: x: log 2.0, replay 2.5")

    def test_a_missing_message_is_reported(self):
        d = vc.compare(outs((1, odometry(0, 5000, 1.0)), (2, odometry(1, 10000, 1.0))),
                       outs((1, odometry(0, 5000, 1.0))), T.decode, "base")
        self.assertEqual((d.tick, d.logged, d.replayed), (2, "published", "not published"))

    def test_status_wall_clock_fields_and_extra_statuses_are_forgiven(self):
        logged = outs((2, status(10000, pid=11, seq=1)))
        rerun = outs((2, status(10000, pid=99, seq=7)), (4, status(20000)))
        self.assertIsNone(vc.compare(logged, rerun, T.decode, "base"))
        # ... but not its other fields.
        d = vc.compare(logged, outs((2, status(10000, cycles=2))), T.decode, "base")
        self.assertEqual((d.field, d.logged, d.replayed), ("cycles", 1, 2))

    def test_a_status_of_the_previous_tick_in_a_window_is_liveness(self):
        # Published on the wall clock before the task ran: stamped with the previous tick.
        self.assertIsNone(vc.compare(outs((2, status(10000))), outs((2, status(10000)), (3, status(10000, cycles=9))),
                                     T.decode, "base"))


if __name__ == "__main__":
    unittest.main(verbosity=2)
