"""Helpers of the replay, plot and video tests: they drive ./hibre as a user
does, and read logs with the venv's PyPI lcm and the generated types (the
test re-runs itself in the venv that `./hibre venv` makes)."""
import os
import subprocess
import sys

SOURCE = os.environ.get("HIBRE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("HIBRE_BIN", os.path.join(SOURCE, "build", "bin"))
BUILD = os.path.dirname(os.path.abspath(BIN))
HIBRE = os.path.join(SOURCE, "hibre")
ENV = dict(os.environ, HIBRE_BUILD_DIR=BUILD)


def in_venv():
    """Re-executes the calling test under the venv's Python unless lcm is importable."""
    try:
        import lcm  # noqa: F401
        import hibre  # noqa: F401  (the generated types)
        return
    except ImportError:
        pass
    if os.environ.get("HIBRE_TEST_IN_VENV"):
        raise SystemExit("the venv has no lcm package")
    python = subprocess.run([HIBRE, "venv"], capture_output=True, text=True, env=ENV, check=True).stdout.strip()
    env = dict(ENV, HIBRE_TEST_IN_VENV="1",
               PYTHONPATH=os.pathsep.join([os.path.join(SOURCE, "tools", "py"),
                                           os.path.join(BUILD, "lcmtypes", "python"),
                                           os.path.dirname(os.path.abspath(__file__)),
                                           os.environ.get("PYTHONPATH", "")]),
               HIBRE_LCMTYPES_PYTHON=os.path.join(BUILD, "lcmtypes", "python"), MPLBACKEND="Agg")
    os.execve(python, [python, "-u", os.path.abspath(sys.argv[0]), *sys.argv[1:]], env)


def hibre(*args, timeout=280):
    """./hibre ARGS; returns the CompletedProcess (text)."""
    return subprocess.run([HIBRE, *args], capture_output=True, text=True, env=ENV, timeout=timeout)


def run_mission(name, out):
    """./hibre run NAME --out OUT (which also draws the plots)."""
    return hibre("run", name, "--out", out, "--no-progress", "--dead-after", "5")


def events(path):
    import lcm
    return list(lcm.EventLog(path, "r"))


def decoder():
    from hibre_tools.logio import Types
    return Types()


def write_log(path, events_):
    """Writes (timestamp, channel, data) events as a new LCM log."""
    import lcm
    log = lcm.EventLog(path, "w", overwrite=True)
    for ts, ch, data in events_:
        log.write_event(ts, ch, data)
    log.close()


def alter(src, dst, channel, from_tick, change):
    """Copies a log, applying change(msg) to every message on `channel` logged
    after tick `from_tick`; returns the tick before which the first altered one
    is fed (the tick that follows it in the log)."""
    types = decoder()
    tick_t = types["clock_tick_t"]
    out, tick, first, pending = [], 0, None, False
    for e in events(src):
        data = e.data
        if e.channel == "HIBRE/clock/tick":
            tick = tick_t.decode(e.data).tick
            if pending and first is None:
                first = tick
        elif e.channel == channel and tick >= from_tick:
            m = types.decode(e.data)
            change(m)
            data = m.encode()
            pending = True
        out.append((e.timestamp, e.channel, data))
    write_log(dst, out)
    return first


def first_output_tick_from(log, channels, module, tick):
    """The first tick >= `tick` in which the log shows `module` publishing on one
    of `channels` while it ran the tick (between the tick and its ack)."""
    types = decoder()
    tick_t, ack_t = types["clock_tick_t"], types["tick_ack_t"]
    current, in_tick = 0, False
    for e in events(log):
        if e.channel == "HIBRE/clock/tick":
            t = tick_t.decode(e.data)  # only a module the tick names runs it
            current, in_tick = t.tick, module in t.due
        elif e.channel == "HIBRE/clock/ack":
            a = ack_t.decode(e.data)
            if a.module == module and a.tick == current:
                in_tick = False
        elif e.channel in channels and in_tick and current >= tick:
            return current
    return None
