"""Two lockstep runs' logs compared channel by channel: the check that a
change meant to save CPU (a faster renderer, encoder or decoder) changed
nothing a module or the evaluation sees.

    python -m hibre_tools.logdiff A.lcmlog B.lcmlog [--ignore REGEX]... [--frames-only] [--tail N]

Per channel, the sequences of messages are compared in order (the order
across channels within a tick depends on the network, not on the run).
Camera frames (image_t) are compared by their decoded pixels, so that two
encoders of the same frames agree; every other message by its bytes.
Ignored by default what differs between two runs of one build: the status
posters (pids, durations), requests and replies (the clients' request ids),
the clock's ticks and acknowledgements (resends depend on the wall clock),
LCM's self test. Prints one line per channel and exits 1 when any differs.
`hibre_tools.verify` checks one module's determinism; this checks that two
builds run the same mission alike."""
import argparse
import re
import sys

from hibre_tools.image import FrameError, gray_pixels
from hibre_tools.logio import Log, Types

DEFAULT_IGNORED = [r"/status$", r"/(request|reply)$", r"^HIBRE/clock/", r"^LCM_SELF_TEST$"]


def channel_payloads(path, types, ignored):
    """{channel: [payload bytes or decoded frame bytes]} of a log."""
    image_fp = types["image_t"]._get_packed_fingerprint()
    out = {}
    for event in Log(path):
        if any(r.search(event.channel) for r in ignored):
            continue
        data = bytes(event.data)
        if data[:8] == image_fp:
            msg = types.decode(data)
            try:
                data = b"frame:" + gray_pixels(msg) if msg is not None else data
            except FrameError as e:
                data = b"bad frame: " + str(e).encode()
        out.setdefault(event.channel, []).append(data)
    return out


def compare(a, b, tail=2):
    """Lines of the report and whether both logs agree. A run stops at a
    moment of the wall clock, so a channel may have up to `tail` messages
    more at its end in one log (two runs of one build do): the same up to
    the shorter's end agrees, if both have some."""
    lines, same = [], True
    for ch in sorted(set(a) | set(b)):
        ma, mb = a.get(ch, []), b.get(ch, [])
        first = next((i for i, (x, y) in enumerate(zip(ma, mb)) if x != y), None)
        if first is None and len(ma) == len(mb):
            lines.append(f"same      {ch}: {len(ma)} messages")
            continue
        if first is None and ma and mb and abs(len(ma) - len(mb)) <= tail:
            lines.append(f"same      {ch}: {len(ma)} vs {len(mb)} messages, the same up to the shorter's end")
            continue
        same = False
        where = f"first difference at message {first}" if first is not None else "one is longer"
        lines.append(f"DIFFERENT {ch}: {len(ma)} vs {len(mb)} messages, {where}")
    return lines, same


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--ignore", action="append", default=[], help="a channel regex to leave out (repeatable)")
    p.add_argument("--frames-only", action="store_true", help="compare the camera frames only")
    p.add_argument("--tail", type=int, default=2,
                   help="messages a channel may have more at its end in one log (default 2; the runs' ends)")
    args = p.parse_args(argv)
    types = Types()
    ignored = [re.compile(r) for r in DEFAULT_IGNORED + args.ignore]
    a = channel_payloads(args.a, types, ignored)
    b = channel_payloads(args.b, types, ignored)
    if args.frames_only:
        keep = lambda d: {c: m for c, m in d.items() if m and m[0][:6] == b"frame:"}
        a, b = keep(a), keep(b)
        if not a:
            print(f"hibre: {args.a}: no camera frames", file=sys.stderr)
            return 2
    lines, same = compare(a, b, args.tail)
    print("\n".join(lines))
    print("the logs agree" if same else "the logs DIFFER")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
