"""replay --verify MODULE: reruns one module of a run on what the log says it
received, in lockstep, and compares what it publishes with what the log holds.

A fresh MODULE process starts with the run's parameters (the run folder's
mission.yaml) and `--clock sim`; this process is its clock source: before
each logged tick it publishes the module's logged inputs and requests of that
interval, then the tick, and waits for the module's ack (the wire protocol of
framework/runtime/README.md, "Clocks")."""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from . import logio, verify_core
from .replay import lcm_url, open_bus

RESEND_S, ACK_TIMEOUT_S, STARTUP_TIMEOUT_S = 0.02, 5.0, 15.0
# The rerun's own bus when none is given (./hibre runs it in a private network
# namespace): LCM's default group, with room for the camera frames it feeds,
# which come back to its own socket too.
OWN_URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608"


class Failure(Exception):
    """Bad input or a module that cannot be run: exit 2 with this message."""
    code = 2


class ModuleFailure(Failure):
    """The rerun module died or stopped acknowledging: it did not behave as logged (exit 1)."""
    code = 1


def output_tail(f, lines=10):
    f.seek(0)
    text = f.read().decode(errors="replace").strip().splitlines()
    return ("; its last output:\n  " + "\n  ".join(text[-lines:])) if text else ""


def bin_dir():
    return os.environ.get("HIBRE_BIN") or os.path.join(
        os.path.dirname(logio.lcmtypes_dir()), "..", "bin")


def original_mission_dir(run_dir):
    """Where the run's mission file was (a binary path with a / is relative to
    it), from summary.json; the run folder when that is unknown."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return os.path.dirname(json.load(f)["mission_file"])
    except (OSError, ValueError, KeyError, TypeError):
        return run_dir


def module_command(run_dir, name, url):
    """The module's command line as the supervisor builds it (run_plan.cpp)."""
    import yaml
    path = os.path.join(run_dir, "mission.yaml")
    try:
        with open(path) as f:
            mission = yaml.safe_load(f)
    except OSError as e:
        raise Failure(f"{path}: cannot read the run's mission ({e.strerror}); --verify needs "
                      "the run folder's mission.yaml beside the log")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f":{mark.line + 1}" if mark else ""
        raise Failure(f"{path}{line}: not YAML: {getattr(e, 'problem', e)}")
    modules = (mission or {}).get("modules") or []
    spec = next((m for m in modules if isinstance(m, dict) and m.get("name") == name), None)
    if spec is None or name == "sim":
        names = ", ".join(str(m.get("name")) for m in modules if isinstance(m, dict) and m.get("name") != "sim")
        raise Failure(f"{path}: no module '{name}' to verify (the run's modules: {names})")
    binary = str(spec.get("binary", ""))
    if "/" in binary and not os.path.isabs(binary):
        binary = os.path.join(original_mission_dir(run_dir), binary)
    exe = binary if "/" in binary else (
        os.path.join(bin_dir(), binary) if os.access(os.path.join(bin_dir(), binary), os.X_OK)
        else shutil.which(binary))
    if not exe or not os.access(exe, os.X_OK):
        raise Failure(f"{path}: module '{name}': binary '{binary}' not found")
    argv = [exe, "--name", name, "--clock", "sim"] + (["--lcm-url", url] if url else [])
    if spec.get("parameters"):
        argv += ["--params", json.dumps(spec["parameters"])]
    return argv


def interface(argv):
    out = subprocess.run([argv[0], "--interface"], capture_output=True, text=True, timeout=30)
    if out.returncode != 0:
        raise Failure(f"{argv[0]} --interface failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


class Rerun:
    """The fresh module process and its lockstep clock."""

    def __init__(self, lc, types, name, outputs):
        self.lc, self.name, self.types = lc, name, types
        self.outputs, self.tick, self.in_tick, self.acked, self.utime = [], 0, False, 0, 0
        self.status_seen = False
        self.tick_t, self.ack_t = types["clock_tick_t"], types["tick_ack_t"]
        for ch in sorted(outputs):
            lc.subscribe(ch, self.on_output).set_queue_capacity(10000)
        lc.subscribe(verify_core.ACK, self.on_ack).set_queue_capacity(10000)

    def on_output(self, channel, data):
        if channel == f"HIBRE/{self.name}/status":
            self.status_seen = True
        self.outputs.append(verify_core.Output(self.tick, self.in_tick, channel, bytes(data), self.utime))

    def on_ack(self, channel, data):
        a = self.ack_t.decode(data)
        if a.module == self.name and a.tick == self.tick:
            self.acked, self.in_tick = a.tick, False

    def wait(self, proc, done, timeout, what):
        deadline = time.monotonic() + timeout
        while not done():
            if proc.poll() is not None:
                raise Failure(f"the module exited (code {proc.returncode}) {what}{output_tail(proc.output)}")
            if time.monotonic() > deadline:
                raise Failure(f"the module did not answer within {timeout:g} s {what}{output_tail(proc.output)}")
            self.lc.handle_timeout(int(RESEND_S * 1000))

    def step(self, proc, step):
        for channel, data in step.feed:
            self.lc.publish(channel, data)
        # Named due at every tick, as when every member acknowledged every
        # tick: it steps only when its period has come, so it publishes what
        # the run did, and waiting for its ack keeps each output in its tick.
        t = self.tick_t()
        t.tick, t.utime = step.tick, step.utime
        t.due, t.n_due = [self.name], 1
        data = t.encode()
        self.tick, self.in_tick, self.utime = step.tick, True, step.utime
        deadline = time.monotonic() + ACK_TIMEOUT_S
        while self.acked != step.tick:
            self.lc.publish(verify_core.TICK, data)  # resent until acked: LCM is best-effort
            self.lc.handle_timeout(int(RESEND_S * 1000))
            if proc.poll() is not None:
                raise ModuleFailure(f"the module exited (code {proc.returncode}) at tick "
                                    f"{step.tick}{output_tail(proc.output)}")
            if time.monotonic() > deadline:
                raise ModuleFailure(f"the module stopped acknowledging at tick {step.tick}")


def run(args):
    types = logio.Types()
    run_dir = os.path.dirname(os.path.abspath(args.log))
    url = lcm_url(args.lcm_url) or OWN_URL
    argv = module_command(run_dir, args.verify, url)
    inputs, outputs = verify_core.channels_of(interface(argv), args.verify)
    log = logio.Log(args.log)
    plan = verify_core.make_plan(log, types, args.verify, inputs, outputs)
    if not plan.steps:
        raise Failure(f"{args.log}: no lockstep ticks in the log: --verify needs a run of clock: sim")
    lc = open_bus(url)
    rerun = Rerun(lc, types, args.verify, outputs)
    # Its output goes to a file (a pipe nobody reads would block it when full).
    output = tempfile.TemporaryFile()
    proc = subprocess.Popen(argv, stdout=output, stderr=subprocess.STDOUT)
    proc.output = output
    try:
        # Its first status says it has subscribed to everything.
        rerun.wait(proc, lambda: rerun.status_seen, STARTUP_TIMEOUT_S, "at start")
        rerun.outputs.clear()
        started = time.monotonic()
        for i, step in enumerate(plan.steps):
            rerun.step(proc, step)
            if not args.quiet and i % 500 == 0:
                print(f"verify: tick {step.tick} of {plan.steps[-1].tick}", file=sys.stderr, flush=True)
        # What came after the last tick (a final request): fed, and its
        # replies collected until the module falls silent.
        for channel, data in plan.trailing:
            lc.publish(channel, data)
        # (The status poster keeps coming at 5 Hz of wall time: not counted.)
        status = f"HIBRE/{args.verify}/status"
        replies = lambda: sum(1 for o in rerun.outputs if o.channel != status)
        count, quiet_since, drain_end = -1, time.monotonic(), time.monotonic() + 3.0
        while time.monotonic() - quiet_since < 0.3 and time.monotonic() < drain_end:
            if replies() != count:
                count, quiet_since = replies(), time.monotonic()
            lc.handle_timeout(50)
        wall = time.monotonic() - started
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        output.close()
    # Only the ticks the log saw the module finish: the run's last tick may be
    # cut (the log closed, or was damaged, before the module's outputs).
    last = plan.last_acked
    keep = lambda outs: [o for o in outs if o.tick <= last and o.tick > 0]
    diff = verify_core.compare(keep(plan.expected), keep(rerun.outputs), types.decode, args.verify)
    utime = {s.tick: s.utime for s in plan.steps}
    if diff:
        print(f"{diff} (t = {utime.get(diff.tick, 0) * 1e-6:.3f} s)")
        return 1
    n = len(keep(plan.expected))
    print(f"identical: {args.verify} over {len(plan.steps)} ticks ({wall:.1f} s), "
          f"{n} logged messages on {', '.join(sorted({o.channel for o in keep(plan.expected)}))}")
    return 0


def main(args):
    try:
        return run(args)
    except Failure as e:
        print(f"hibre replay --verify {args.verify}: {e}", file=sys.stderr)
        return e.code
