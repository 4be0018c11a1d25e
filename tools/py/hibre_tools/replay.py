"""hibre replay LOG: publishes a run's logged messages again over LCM, in
their order and at their pace on the run's clock (the simulated clock of a
lockstep run), so that `hibre status`, `hibre watch` and LCM's own tools see
the run again. `--verify MODULE` instead reruns one module on the log (verify.py)."""
import argparse
import os
import re
import sys
import time

from . import logio



def lcm_url(arg):
    """The URL given, else $HIBRE_LCM_URL, else "": LCM's default (multicast
    with ttl=0, the group and port hibre uses; modules add a larger receive
    buffer, which a publisher does not need)."""
    return arg or os.environ.get("HIBRE_LCM_URL") or ""


def open_bus(url):
    import lcm
    try:
        return lcm.LCM(url)
    except (RuntimeError, OSError) as e:
        raise SystemExit(f"hibre: cannot open LCM on {url or 'its default URL'} ({e}); for udpm, is there a "
                         "multicast route? (see tools/netns-run)")


class Progress:
    """One progress line on stderr, redrawn at most every half second."""

    def __init__(self, quiet, size):
        self.quiet, self.size, self.last = quiet, max(size, 1), 0.0
        self.tty = sys.stderr.isatty()

    def show(self, t, sent, pos, final=False):
        now = time.monotonic()
        if self.quiet or (not final and now - self.last < 0.5):
            return
        self.last = now
        line = f"replay: t = {t:8.3f} s, {sent} messages sent, {100.0 * pos / self.size:5.1f} % of the log"
        # On a terminal the line is redrawn in place; in a file, one line each time.
        end = "\n" if final or not self.tty else ""
        print(("\r" if self.tty else "") + line, end=end, file=sys.stderr, flush=True)


def replay(args):
    types = logio.Types()
    clock = logio.RunClock(types)
    channels = re.compile(args.channels) if args.channels else None
    lc = open_bus(lcm_url(args.lcm_url))
    progress = Progress(args.quiet, os.path.getsize(args.log))
    start_wall, start_t, sent, t = None, None, 0, 0.0
    log = logio.Log(args.log)
    for event in log:
        t = clock.advance(event)
        if args.from_s is not None and t < args.from_s:
            continue
        if args.to_s is not None and t > args.to_s:
            break
        if channels and not channels.fullmatch(event.channel):
            continue
        if start_wall is None:
            start_wall, start_t = time.monotonic(), t
        if args.speed > 0:
            delay = start_wall + (t - start_t) / args.speed - time.monotonic()
            if delay > 0:
                time.sleep(delay)
        lc.publish(event.channel, event.data)
        sent += 1
        progress.show(t, sent, log.position)
    progress.show(t, sent, log.position, final=True)
    return 0


def parse(argv):
    p = argparse.ArgumentParser(prog="hibre replay", description=__doc__.split("\n\n")[0])
    p.add_argument("log", help="a run's run.lcmlog (or any LCM log of hibre's types)")
    p.add_argument("--speed", type=float, default=1.0,
                   help="times the logged pace; 0: as fast as possible (default 1)")
    p.add_argument("--channels", help="only the channels matching this regular expression")
    p.add_argument("--from", dest="from_s", type=float, help="start at this run time (s)")
    p.add_argument("--to", dest="to_s", type=float, help="stop after this run time (s)")
    p.add_argument("--verify", metavar="MODULE",
                   help="rerun MODULE in lockstep on the log and compare its posters")
    p.add_argument("--lcm-url", help="LCM URL (default: $HIBRE_LCM_URL or hibre's)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress line")
    args = p.parse_args(argv)
    if args.speed < 0:
        p.error("--speed must be >= 0")
    if args.channels:
        try:
            re.compile(args.channels)
        except re.error as e:
            p.error(f"--channels: not a regular expression: {e}")
    if not os.path.isfile(args.log):
        p.error(f"{args.log}: no such file")
    if args.verify and (args.channels or args.from_s is not None or args.to_s is not None
                        or args.speed != 1.0):
        p.error("--verify reruns the whole log in lockstep: it takes no --speed, --channels, "
                "--from or --to")
    return args


def main(argv=None):
    args = parse(sys.argv[1:] if argv is None else argv)
    if args.verify:
        from . import verify
        return verify.main(args)
    return replay(args)


if __name__ == "__main__":
    sys.exit(main())
