"""Reading a run's log: LCM's EventLog, hibre's generated types, and the
run's clock.

A log cut short (power lost mid-run) or damaged is read up to the damage:
`Log` says on stderr at which byte (a cut ends the reading, damaged bytes in
the middle are skipped to the next sound event) and never raises."""
import importlib
import os
import pkgutil
import struct
import sys
from types import SimpleNamespace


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


SYNC = b"\xed\xa1\xda\x01"
HEADER = struct.Struct(">4sqqii")  # sync, event number, timestamp, channel length, data length
MAX_CHANNEL = 256


class Log:
    """A log's events in order (iterate it). Damage is reported to warn(text)
    (default: stderr) with its byte offset: damaged bytes are skipped to the
    next sound event, a cut ends the reading. `position` is the byte offset
    read so far, `size` the file's, `damaged` whether anything was wrong.

    Every event header is checked before LCM's reader reads it: the PyPI
    reader trusts the lengths it reads and crashes on absurd ones."""

    def __init__(self, path, warn=None):
        import lcm  # the venv's PyPI lcm; imported here so that --help works without it
        self.path = path
        self.warn = warn or (lambda text: print(text, file=sys.stderr))
        try:
            self.size = os.path.getsize(path)
            self._log = lcm.EventLog(path, "r")
            self._raw = open(path, "rb")
        except (OSError, ValueError) as e:
            raise SystemExit(f"hibre: {path}: cannot open the log: {e}")
        self.position = 0
        self.count = 0
        self.damaged = False

    def _header(self, pos):
        """'ok', 'cut' (the event runs past the end) or 'bad', for an event at pos."""
        self._raw.seek(pos)
        head = self._raw.read(HEADER.size)
        if len(head) < HEADER.size:
            # A header cut short: a cut if what is there begins as a header does
            # (the sync word, or as much of it as was written).
            return "cut" if head[:len(SYNC)] == SYNC[:len(head)] else "bad"
        sync, _, _, clen, dlen = HEADER.unpack(head)
        if sync != SYNC or not 0 < clen <= MAX_CHANNEL or dlen < 0:
            return "bad"
        return "ok" if pos + HEADER.size + clen + dlen <= self.size else "cut"

    def _end(self, pos):
        """The offset after the event at pos, whose header is sound."""
        self._raw.seek(pos)
        _, _, _, clen, dlen = HEADER.unpack(self._raw.read(HEADER.size))
        return pos + HEADER.size + clen + dlen

    def _raw_event(self, pos):
        """The event at pos read from its bytes (fields as LCM's Event), or
        None when its channel is not UTF-8."""
        self._raw.seek(pos)
        _, number, utime, clen, dlen = HEADER.unpack(self._raw.read(HEADER.size))
        channel = self._raw.read(clen)
        try:
            channel = channel.decode("utf-8")
        except UnicodeDecodeError:
            return None
        return SimpleNamespace(eventnum=number, timestamp=utime, channel=channel,
                               data=self._raw.read(dlen))

    def _next_sound(self, pos):
        """The offset of the next event with a sound header after pos, or None."""
        chunk = 1 << 20
        while pos < self.size:
            self._raw.seek(pos)
            buf = self._raw.read(chunk + 3)
            k = buf.find(SYNC, 1)
            while k >= 0:
                if self._header(pos + k) == "ok":
                    return pos + k
                k = buf.find(SYNC, k + 1)
            pos += chunk
        return None

    def __iter__(self):
        path, size = self.path, self.size
        while self.position < size:
            state = self._header(self.position)
            if state != "ok":
                self.damaged = True
                nxt = self._next_sound(self.position)
                if nxt is None:
                    what = ("the log is cut inside an event (the run ended without closing it)"
                            if state == "cut" else "damaged to the end")
                    self.warn(f"{path}: byte {self.position} of {size}: {what}; read "
                              f"{self.count} events up to there")
                    return
                self.warn(f"{path}: bytes {self.position} to {nxt}: damaged, skipped; reading on")
                self.position = nxt
            try:
                self._log.seek(self.position)
                event = self._log.read_next_event()
            except Exception:  # the C reader's errors surface as IOError/ValueError
                event = None
            if event is None:
                # LCM's C reader refuses a sound event that damage follows (it
                # checks the next header too): the header is checked, so read
                # the event from its bytes.
                event = self._raw_event(self.position)
            if event is None:
                self.damaged = True
                end = self._end(self.position)
                self.warn(f"{path}: bytes {self.position} to {end}: an event whose channel "
                          f"is not text, skipped")
                self.position = end
                continue
            self.count += 1
            # The event's end from its checked header, not LCM's tell(): after
            # an event the C reader has read a byte ahead when a cut follows.
            self.position = self._end(self.position)
            yield event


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
