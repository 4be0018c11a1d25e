"""Helpers for the supervisor's process tests: run `hibre-supervisor`, follow
its event lines, find what is left of a run."""
import json
import os
import signal
import subprocess
import threading
import time

BIN = os.environ.get("HIBRE_BIN", os.path.join(os.path.dirname(__file__), "..", "..", "build", "bin"))
SOURCE = os.environ.get("HIBRE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SUPERVISOR = os.path.join(BIN, "hibre-supervisor")
WORLD = os.path.join(SOURCE, "sim", "worlds", "empty_room.yaml")


def env(isolate=True):
    """The supervisor's environment. The tests run in a private network
    namespace already (tools/netns-run sets HIBRE_IN_NETNS); dropping that
    mark makes the supervisor go through its own isolation too, as it does
    for users, so the test's namespace stays quiet for playback."""
    e = dict(os.environ)
    if isolate:
        e.pop("HIBRE_IN_NETNS", None)
    return e


class Run:
    """hibre-supervisor run ... in the background, its stderr read line by
    line by a thread, so a test can wait for an event line."""

    def __init__(self, *args, isolate=True):
        self.proc = subprocess.Popen([SUPERVISOR, "run", *args, "--no-progress"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                     env=env(isolate))
        self.lines = []
        self._cv = threading.Condition()
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        for line in self.proc.stderr:
            with self._cv:
                self.lines.append(line.rstrip("\n"))
                self._cv.notify_all()
        self.proc.stderr.close()
        with self._cv:
            self._cv.notify_all()

    def wait_line(self, words, timeout=30):
        """The first line containing `words` (waits for it)."""
        deadline = time.time() + timeout
        with self._cv:
            while True:
                for line in self.lines:
                    if words in line:
                        return line
                if self.proc.poll() is not None and not self._reader.is_alive():
                    raise AssertionError(f"no line with {words!r}; stderr:\n" + self.text())
                left = deadline - time.time()
                if left <= 0:
                    raise AssertionError(f"no line with {words!r} in {timeout} s; stderr:\n" + self.text())
                self._cv.wait(min(left, 0.2))

    def pid_of(self, module):
        """The pid of a module, from the supervisor's 'started NAME (pid N)' line."""
        line = self.wait_line(f"started {module} (pid ")
        return int(line.split("(pid ")[1].split(")")[0])

    def wait(self, timeout=120):
        code = self.proc.wait(timeout=timeout)
        self._reader.join(timeout=10)
        return code

    def text(self):
        return "\n".join(self.lines)

    def signal(self, sig):
        self.proc.send_signal(sig)


def run(*args, isolate=True, timeout=120):
    """Runs the supervisor to its end: (exit code, stderr text)."""
    r = Run(*args, isolate=isolate)
    code = r.wait(timeout)
    return code, r.text()


def summary(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def processes_of_run(out_dir):
    """Processes whose environment marks them as the run's (HIBRE_RUN_DIR),
    however deep below the supervisor they were started."""
    mark = ("HIBRE_RUN_DIR=" + out_dir).encode()
    found = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                if mark in f.read().split(b"\0"):
                    with open(f"/proc/{pid}/stat") as s:
                        state = s.read().rsplit(")", 1)[1].split()[0]
                    if state != "Z":
                        found.append(int(pid))
        except OSError:
            pass
    return found


def alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as s:
            return s.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def wait_gone(pids, timeout=3.0):
    """The pids still alive after `timeout` (the guardian may take a moment)."""
    deadline = time.time() + timeout
    while True:
        left = [p for p in pids if alive(p)]
        if not left or time.time() > deadline:
            return left
        time.sleep(0.05)


MODULES_SIM_BASE_SICK = """
modules:
  - name: sim
    binary: hibre-sim
  - name: base
    binary: hibre-base
{base_restart}
  - name: sick
    binary: hibre-sick
{sick_restart}
"""


def square_mission(path, sides=4, base_restart="", sick_restart="", clock="sim", extra=""):
    """A drive-square mission written to `path`: `sides` straight sides of
    1 m, each followed by a quarter turn."""
    tasks = []
    for i in range(1, sides + 1):
        tasks.append(f"""  - name: side-{i}
    module: base
    service: SetVelocity
    args: {{v: 0.25, w: 0.0, pan_rate: 0.0, duration_s: 4.0}}
    timeout_s: 6
  - name: turn-{i}
    module: base
    service: SetVelocity
    args: {{v: 0.0, w: 0.5, pan_rate: 0.0, duration_s: 3.14159265}}
    timeout_s: 6""")
    text = f"""world: {WORLD}
clock: {clock}
timeout_s: 120
""" + MODULES_SIM_BASE_SICK.format(
        base_restart=f"    restart: {base_restart}" if base_restart else "",
        sick_restart=f"    restart: {sick_restart}" if sick_restart else "") + """
tasks:
""" + "\n".join(tasks) + "\n" + extra
    with open(path, "w") as f:
        f.write(text)
    return path
