"""Reading a run's log: LCM's EventLog, hibre's generated types, and the
run's clock.

A log cut short (power lost mid-run) or damaged is read up to the damage:
`Log` reports once, on stderr, where it stopped, and never raises."""
import importlib
import os
import pkgutil
import sys


def lcmtypes_dir():
    """The generated Python lcmtypes: $HIBRE_LCMTYPES_PYTHON, else the build's."""
    env = os.environ.get("HIBRE_LCMTYPES_PYTHON")
    if env:
        return env
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.path.join(os.path.dirname(root), "build", "lcmtypes", "python")


class Types:
    """Every hibre type, by its packed fingerprint (the first 8 bytes of a message)."""

    def __init__(self, pydir=None):
        pydir = pydir or lcmtypes_dir()
        if not os.path.isdir(os.path.join(pydir, "hibre")):
            raise SystemExit(f"hibre: no generated Python lcmtypes in {pydir} (run ./hibre build)")
        if pydir not in sys.path:
            sys.path.insert(0, pydir)
        package = importlib.import_module("hibre")
        self.by_fingerprint = {}
        self.by_name = {}
        for info in pkgutil.iter_modules(package.__path__):
            cls = getattr(importlib.import_module("hibre." + info.name), info.name, None)
            if cls is None or not hasattr(cls, "_get_packed_fingerprint"):
                continue
            self.by_fingerprint[cls._get_packed_fingerprint()] = cls
            self.by_name[info.name] = cls

    def __getitem__(self, name):
        return self.by_name[name]

    def decode(self, data):
        """The message, or None when its type is unknown or its bytes are damaged."""
        cls = self.by_fingerprint.get(bytes(data[:8]))
        if cls is None:
            return None
        try:
            return cls.decode(data)
        except Exception:  # a damaged payload: struct.error, ValueError, UnicodeError...
            return None


class Log:
    """A log's events in order (iterate it); stops at the first damage, with one
    message to warn(text) (default: stderr). `position` is the byte offset
    read so far, `size` the file's."""

    def __init__(self, path, warn=None):
        import lcm  # the venv's PyPI lcm; imported here so that --help works without it
        self.path = path
        self.warn = warn or (lambda text: print(text, file=sys.stderr))
        try:
            self.size = os.path.getsize(path)
            self._log = lcm.EventLog(path, "r")
        except (OSError, ValueError) as e:
            raise SystemExit(f"hibre: {path}: cannot open the log: {e}")
        self.position = 0
        self.count = 0
        self.damaged = False

    def __iter__(self):
        path, size, expected = self.path, self.size, None
        while True:
            try:
                event = self._log.read_next_event()
            except Exception as e:  # the C reader's errors surface as IOError/ValueError
                self.damaged = True
                self.warn(f"{path}: byte {self.position}: unreadable event after event "
                          f"{self.count} ({e}); the rest of the log is skipped")
                return
            if event is None:
                break
            # LCM's reader skips bytes to the next sync word on damage: the
            # event numbers then jump. Say so, and go on with what follows.
            if expected is not None and event.eventnum != expected:
                self.damaged = True
                self.warn(f"{path}: byte {self.position}: damaged bytes skipped (events "
                          f"{expected} to {event.eventnum - 1} lost)")
            expected = event.eventnum + 1
            self.count += 1
            self.position = self._log.tell()
            yield event
        if self.position < size:
            self.damaged = True
            self.warn(f"{path}: byte {self.position} of {size}: the log is cut inside an "
                      f"event (the run ended without closing it); read {self.count} "
                      f"complete events up to there")


def is_tick(event):
    return event.channel == "HIBRE/clock/tick"


class RunClock:
    """The run's time in seconds: the simulated clock of the last tick in a
    lockstep log, else the log's timestamps from its first event."""

    def __init__(self, types):
        self.tick_type = types["clock_tick_t"]
        self.first_stamp = None
        self.sim = False
        self.now = 0.0
        self.tick = 0

    def advance(self, event):
        """Updates the clock with an event; returns the run time of the event."""
        if self.first_stamp is None:
            self.first_stamp = event.timestamp
        if is_tick(event):
            try:
                t = self.tick_type.decode(event.data)
                self.sim = True
                self.tick = t.tick
                self.now = t.utime * 1e-6
            except Exception:
                pass
        elif not self.sim:
            self.now = (event.timestamp - self.first_stamp) * 1e-6
        return self.now
