"""Helpers for tests that run hibre's processes: start modules, run the CLI."""
import json
import os
import signal
import subprocess
import time

BIN = os.environ.get("HIBRE_BIN", os.path.join(os.path.dirname(__file__), "..", "build", "bin"))


def cli(*args, timeout=30):
    """Runs `hibre-cli ARGS`; returns the CompletedProcess (text)."""
    return subprocess.run([os.path.join(BIN, "hibre-cli"), *args], capture_output=True, text=True,
                          timeout=timeout)


def cli_bg(*args, stdout=subprocess.PIPE):
    """Starts `hibre-cli ARGS` in the background. A long-running watcher
    should write to a file (`stdout=`): into an unread pipe it blocks once
    the pipe is full, and the messages it then misses are lost."""
    return subprocess.Popen([os.path.join(BIN, "hibre-cli"), *args], stdout=stdout,
                            stderr=subprocess.PIPE, text=True)


def reply(proc_result):
    return json.loads(proc_result.stdout)


class ModuleProcess:
    """A module process, stopped with SIGTERM at the end (its exit code checked by stop())."""

    def __init__(self, binary, *args, name=None):
        self.name = name or binary.replace("hibre-", "")
        self.proc = subprocess.Popen([os.path.join(BIN, binary), *args], stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True)

    def wait_ready(self, timeout=10.0):
        """Waits until the module answers its Interface service."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"{self.name} exited: {self.proc.stdout.read()}")
            if cli("list", self.name, "--timeout", "0.5", "--json").returncode == 0:
                return self
        raise RuntimeError(f"{self.name} did not come up within {timeout} s")

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            return None

    def kill(self):
        self.proc.kill()
        self.proc.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        if self.proc.stdout:
            self.proc.stdout.close()
