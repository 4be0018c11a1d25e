"""Issue 9, defect 1: no packet can stall a module.

One 44-byte request_t whose payload_size is 0x7fffffff made lcm-gen's decoder
allocate and zero 2 GB before it found the bytes missing. Here every module
(sim, base, sick, tracker, servo, example) runs as a process, and each gets,
on its request channel and on each input channel its interface declares,
messages of that channel's type with every length field set to hostile values
(from hibre-lcm-hostile), sent by a raw LCM sender of our own (lcm_raw.py),
plus an oversize request. Each module must count every one as undecodable in
its status poster, keep publishing that poster every period, and keep its
memory flat: VmRSS before and after, and VmHWM (the peak, which shows a 2 GB
allocation even once it is freed)."""
import base64
import json
import os
import struct
import subprocess
import tempfile
import time
import unittest

from hibre_proc import BIN, ModuleProcess, cli
from lcm_raw import RawPublisher

SOURCE = os.environ.get("HIBRE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
WORLD = os.path.join(SOURCE, "sim", "worlds", "empty_room.yaml")
HOSTILE = os.environ.get("HIBRE_LCM_HOSTILE", os.path.join(BIN, "hibre-lcm-hostile"))
MODULES = ["sim", "base", "sick", "tracker", "servo", "avoid", "pancomp", "lines", "example"]
BATCH = 10                # LCM queues 30 messages per subscription between two handle()s
MAX_GROWTH_KB = 32 * 1024  # "flat": far below one hostile allocation (2 GB)


def hostile_cases(type_name):
    """[(case, bytes)] of hostile messages of a hibre type, all refused by the guard."""
    out = subprocess.run([HOSTILE, type_name], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return [(j["case"], bytes.fromhex(j["hex"])) for j in map(json.loads, out.stdout.splitlines())]


def dos_request(fingerprint):
    """The 44-byte packet of the issue: a request claiming a 2 GB payload."""
    def string(s):
        b = s.encode() + b"\0"
        return struct.pack(">i", len(b)) + b
    return fingerprint + string("hibre-cli") + struct.pack(">q", 1) + string("Abort") + \
        struct.pack(">i", 0x7FFFFFFF)


def memory_kb(pid):
    """(VmRSS, VmHWM) of a process, in kB."""
    fields = {}
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            key, _, value = line.partition(":")
            fields[key] = value
    return int(fields["VmRSS"].split()[0]), int(fields["VmHWM"].split()[0])


def statuses(module, n):
    r = cli("watch", f"HIBRE/{module}/status", "-n", str(n), "--timeout", "20")
    assert r.returncode == 0, f"{module}: no status poster: {r.stderr}"
    return [json.loads(line)["value"] for line in r.stdout.splitlines()]


class NoPacketStallsAModule(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.procs = {}
        for m in MODULES[1:]:
            cls.procs[m] = ModuleProcess(f"hibre-{m}", "--clock", "wall")
        cls.procs["sim"] = ModuleProcess("hibre-sim", "--world", WORLD, "--clock", "wall", name="sim")
        for p in cls.procs.values():
            p.wait_ready(timeout=30)
        cls.interfaces = {}
        for m in MODULES:
            r = cli("list", m, "--json")
            assert r.returncode == 0, r.stderr
            cls.interfaces[m] = json.loads(r.stdout)
        cls.cases = {}
        cls.raw = RawPublisher()

    @classmethod
    def tearDownClass(cls):
        cls.raw.close()
        for p in cls.procs.values():
            p.stop()
            p.proc.stdout.close()

    def cases_of(self, type_name):
        if type_name not in self.cases:
            self.cases[type_name] = hostile_cases(type_name)
        return self.cases[type_name]

    def undecodable(self, module):
        return statuses(module, 1)[0]["undecodable"]

    def send_counted(self, module, channel, messages, counted):
        """Publishes the messages in batches; when `counted`, waits after each
        batch until the module's status has counted the batch as undecodable."""
        expected = self.undecodable(module)
        for i in range(0, len(messages), BATCH):
            batch = messages[i:i + BATCH]
            for _, data in batch:
                self.raw.publish(channel, data)
            if not counted:
                continue
            expected += len(batch)
            deadline = time.monotonic() + 60
            while (seen := self.undecodable(module)) < expected and time.monotonic() < deadline:
                pass
            self.assertEqual(seen, expected, f"{module} on {channel}: cases {[c for c, _ in batch]}")

    def attack(self, module, extra_uncounted=()):
        proc = self.procs[module].proc
        rss0, hwm0 = memory_kb(proc.pid)
        before = statuses(module, 1)[0]
        request_cases = self.cases_of("request_t")
        fingerprint = request_cases[0][1][:8]
        dos = [("44-byte request, payload_size 0x7fffffff", dos_request(fingerprint))] * 3
        self.assertEqual(len(dos[0][1]), 44)
        sent = 0
        channel = f"HIBRE/{module}/request"
        self.send_counted(module, channel, dos + request_cases, True)
        sent += len(dos) + len(request_cases)
        for inp in self.interfaces[module]["inputs"]:
            cases = self.cases_of(inp["type"].split(".")[-1])
            self.send_counted(module, inp["channel"], cases, True)
            sent += len(cases)
        for other, type_name in extra_uncounted:
            self.send_counted(module, other, self.cases_of(type_name), False)
        # A well-formed request larger than any request may be (64 KiB).
        big = {"header": {"client": "hibre-test", "request_id": 7}, "service": "Abort",
               "payload": base64.b64encode(bytes(70000)).decode()}
        r = cli("publish", channel, "request_t", json.dumps(big))
        self.assertEqual(r.returncode, 0, r.stderr)
        sent += 1

        # Still alive: consecutive status posters, the task still running, every
        # bad message counted, and memory flat.
        after = statuses(module, 3)
        deadline = time.monotonic() + 30
        while after[-1]["undecodable"] < before["undecodable"] + sent and time.monotonic() < deadline:
            after = statuses(module, 3)
        seq = [s["header"]["sequence"] for s in after]
        self.assertEqual(seq, list(range(seq[0], seq[0] + 3)), f"{module}: status posters missing")
        self.assertGreater(after[-1]["cycles"], before["cycles"])
        self.assertEqual(after[-1]["undecodable"], before["undecodable"] + sent)
        self.assertEqual(after[-1]["requests"], before["requests"], "a hostile request was run")
        rss1, hwm1 = memory_kb(proc.pid)
        self.assertLess(rss1 - rss0, MAX_GROWTH_KB, f"{module}: VmRSS {rss0} -> {rss1} kB")
        self.assertLess(hwm1 - hwm0, MAX_GROWTH_KB, f"{module}: VmHWM (peak) {hwm0} -> {hwm1} kB")
        # And it still answers.
        r = cli("call", module, "GetParameters", "--timeout", "10")
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_sim(self):
        # The simulator's motors channel: not counted until the simulator
        # declares it as an input (then the loop over inputs covers it).
        declared = {i["channel"] for i in self.interfaces["sim"]["inputs"]}
        extra = [] if "HIBRE_HW/motors" in declared else [("HIBRE_HW/motors", "hw_motors_t")]
        self.attack("sim", extra)

    def test_base(self):
        self.attack("base")

    def test_sick(self):
        self.attack("sick")

    def test_tracker(self):
        self.attack("tracker")

    def test_servo(self):
        self.attack("servo")

    def test_avoid(self):
        self.attack("avoid")

    def test_pancomp(self):
        self.attack("pancomp")

    def test_example(self):
        self.attack("example")

    def test_lines(self):
        self.attack("lines")

    def test_every_module_has_its_inputs_attacked(self):
        inputs = {m: sorted(i["name"] for i in self.interfaces[m]["inputs"]) for m in MODULES}
        self.assertEqual(inputs["base"], ["command", "encoders", "goal_command", "scan"])
        self.assertEqual(inputs["sick"], ["laser"])
        self.assertEqual(inputs["tracker"], ["image"])
        self.assertEqual(inputs["servo"], ["features", "line", "odometry", "qrep"])
        self.assertEqual(inputs["avoid"], ["goal", "odometry", "scan"])
        self.assertEqual(inputs["pancomp"], ["avoid", "features", "odometry", "servo"])
        self.assertEqual(inputs["lines"], ["image"])
        self.assertEqual(inputs["example"], ["upstream"])


class FigureFiveUnderAttack(unittest.TestCase):
    """The issue's own scenario: three such packets to the base during fig05
    on this (the test's private) network got the base declared dead and the
    mission ended module_failed. Now the mission succeeds and the base counts
    them."""

    def test_three_packets_during_fig05(self):
        tmp = tempfile.TemporaryDirectory(prefix="hibre-hostile-fig05-")
        self.addCleanup(tmp.cleanup)
        out = os.path.join(tmp.name, "run")
        mission = os.path.join(SOURCE, "supervisor", "missions", "fig05.yaml")
        run = subprocess.Popen([os.path.join(BIN, "hibre-supervisor"), "run", mission, "--host-network",
                                "--no-progress", "--out", out],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        raw = RawPublisher()
        try:
            packet = dos_request(hostile_cases("request_t")[0][1][:8])
            first = statuses("base", 1)[0]  # the base is up
            for _ in range(3):
                raw.publish("HIBRE/base/request", packet)
            deadline = time.monotonic() + 30
            while (seen := statuses("base", 1)[0]["undecodable"]) < first["undecodable"] + 3 \
                    and time.monotonic() < deadline:
                pass
            self.assertEqual(seen, first["undecodable"] + 3)
            output, _ = run.communicate(timeout=240)
        finally:
            raw.close()
            if run.poll() is None:
                run.kill()
                run.communicate()
        self.assertEqual(run.returncode, 0, output[-3000:])
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertTrue(summary["success"], summary["outcome"])


if __name__ == "__main__":
    unittest.main()
