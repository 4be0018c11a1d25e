"""The pure part of `replay --verify`: from a log, the lockstep plan for one
module (what to feed it before each tick, what it published in each tick),
and the comparison of two runs' outputs. No LCM, no processes, no clock."""
from dataclasses import dataclass, field

TICK, ACK = "HIBRE/clock/tick", "HIBRE/clock/ack"
# Fields of the status poster that depend on the wall clock or the process,
# not on the module's inputs.
STATUS_IGNORED = {"pid", "last_duration_s", "max_duration_s", "overruns", "header.sequence"}


@dataclass
class Step:
    tick: int
    utime: int
    feed: list = field(default_factory=list)  # (channel, bytes) to publish before the tick


@dataclass
class Output:
    tick: int      # the last tick sent before it was published
    in_tick: bool  # published while the module ran that tick (before its ack)
    channel: str
    data: bytes
    tick_utime: int = 0  # the simulated time of that tick


@dataclass
class Plan:
    steps: list
    expected: list  # Output, in log order
    last_acked: int = 0  # the last tick the log shows the module acknowledging
    trailing: list = field(default_factory=list)  # fed after the last tick (e.g. a final Stop)


def channels_of(interface, name):
    """(inputs, outputs) channels of a module from its --interface JSON."""
    inputs = {i["channel"] for i in interface.get("inputs", [])}
    inputs.add(f"HIBRE/{name}/request")
    outputs = {o["channel"] for o in interface.get("outputs", []) + interface.get("posters", [])}
    outputs.add(f"HIBRE/{name}/reply")
    # An instance runs under its mission name: its own channels follow it.
    module = interface.get("module", name)
    rename = lambda c: c.replace(f"HIBRE/{module}/", f"HIBRE/{name}/", 1)
    return {rename(c) for c in inputs}, {rename(c) for c in outputs}


def make_plan(events, types, name, inputs, outputs):
    """events: the log's events in order. Everything the module received
    between two ticks is fed after its ack of the first and before the second:
    in lockstep, a module handles tick T, acks, then what came after. An
    output is in its tick when the tick names the module as due and the
    module has not acknowledged it yet."""
    tick_t, ack_t = types["clock_tick_t"], types["tick_ack_t"]
    steps, expected, feed = [], [], []
    tick, in_tick, seen, last_acked, utime = 0, False, set(), 0, 0
    for e in events:
        if e.channel == TICK:
            t = tick_t.decode(e.data)
            if t.tick in seen:
                continue  # the source resends a tick until every module acks
            seen.add(t.tick)
            steps.append(Step(t.tick, t.utime, feed))
            # Only a member the tick names steps and acknowledges it: what
            # the others publish after it is not of a tick of theirs.
            feed, tick, in_tick, utime = [], t.tick, name in t.due, t.utime
        elif e.channel == ACK:
            a = ack_t.decode(e.data)
            if a.module == name and a.tick == tick:
                in_tick, last_acked = False, tick
        elif e.channel in inputs:
            feed.append((e.channel, bytes(e.data)))
        elif e.channel in outputs:
            expected.append(Output(tick, in_tick, e.channel, bytes(e.data), utime))
    return Plan(steps, expected, last_acked, feed)


def fields(msg, prefix=""):
    """Flattens an lcm-gen message into (path, value) pairs, in field order."""
    if isinstance(msg, (list, tuple)):
        for i, v in enumerate(msg):
            yield from fields(v, f"{prefix}[{i}]")
        if not msg:
            yield prefix + "[]", 0
        return
    slots = getattr(msg, "__slots__", None)
    if slots is None:
        yield prefix, msg
        return
    for s in slots:
        yield from fields(getattr(msg, s), f"{prefix}.{s}" if prefix else s)


def first_field_difference(a, b, ignored=()):
    """The first (path, value in a, value in b) that differs, or None."""
    fa = [(p, v) for p, v in fields(a) if p not in ignored]
    fb = [(p, v) for p, v in fields(b) if p not in ignored]
    for (pa, va), (pb, vb) in zip(fa, fb):
        if pa != pb:
            return pa, va, f"(no field {pa})"
        if va != vb:
            return pa, va, vb
    if len(fa) != len(fb):
        longer = fa if len(fa) > len(fb) else fb
        p = longer[min(len(fa), len(fb))][0]
        return p, "(absent)" if len(fa) < len(fb) else "(present)", "(absent)" if len(fa) > len(fb) else "(present)"
    return None


@dataclass
class Difference:
    channel: str
    tick: int
    field: str
    logged: object
    replayed: object

    def __str__(self):
        return (f"differs: {self.channel} at tick {self.tick}: {self.field}: "
                f"log {self.logged!r}, replay {self.replayed!r}")


def _status_by_tick(outs, decode):
    # The module also publishes its status on the wall clock (liveness), at
    # any time, which shifts when the next status of its task comes. The
    # task's own are those of a tick's window stamped with the tick's time (a
    # status of the wall clock that precedes the task in that window bears
    # the previous tick's): those are compared, at the ticks both runs have one.
    out = {}
    for o in outs:
        m = decode(o.data) if o.in_tick else None
        if m is not None and m.header.utime == o.tick_utime:
            out[o.tick] = o
    return out


def _replies(outs, decode):
    # A resent request is answered again from the module's cache: one each.
    seen, out = set(), []
    for o in outs:
        if o.data not in seen:
            seen.add(o.data)
            out.append(o)
    return out


def compare(expected, actual, decode, name):
    """The first Difference between two lists of Output, or None. Posters are
    compared message by message, the status poster at the ticks both have one
    (without its wall-clock fields), replies once each in order."""
    channels = sorted({o.channel for o in expected} | {o.channel for o in actual})
    found = []
    for ch in channels:
        exp = [o for o in expected if o.channel == ch]
        act = [o for o in actual if o.channel == ch]
        ignored = ()
        if ch == f"HIBRE/{name}/status":
            e_by, a_by = _status_by_tick(exp, decode), _status_by_tick(act, decode)
            ticks = sorted(set(e_by) & set(a_by))
            exp, act = [e_by[t] for t in ticks], [a_by[t] for t in ticks]
            ignored = STATUS_IGNORED
        elif ch == f"HIBRE/{name}/reply":
            exp, act = _replies(exp, decode), _replies(act, decode)
        d = _first_difference(ch, exp, act, decode, ignored)
        if d:
            found.append(d)
    return min(found, key=lambda d: d.tick) if found else None


def _first_difference(ch, exp, act, decode, ignored):
    for e, a in zip(exp, act):
        if e.data == a.data:
            continue
        me, ma = decode(e.data), decode(a.data)
        if me is None or ma is None:
            return Difference(ch, e.tick, "(bytes)", "undecodable" if me is None else "ok",
                              "undecodable" if ma is None else "ok")
        diff = first_field_difference(me, ma, ignored)
        if diff:
            return Difference(ch, e.tick, *diff)
    if len(exp) > len(act):
        return Difference(ch, exp[len(act)].tick, "(message)", "published", "not published")
    if len(act) > len(exp):
        return Difference(ch, act[len(exp)].tick, "(message)", "not published", "published")
    return None
