"""`hibre call` and `hibre list` print any module's reply as JSON, whatever
bytes it quotes (issue 9, defect 2: every text that reaches JSON is valid
UTF-8). nlohmann refuses to write invalid UTF-8 (type_error.316): the CLI
once died of it (SIGABRT) on a reply that quoted a service name in bytes."""
import json
import os
import subprocess
import unittest

from hibre_proc import BIN, ModuleProcess

FFFD = "\ufffd"


def cli_bytes(*args):
    """hibre-cli with arguments in raw bytes; its output as bytes."""
    return subprocess.run([os.path.join(BIN, "hibre-cli").encode(), *args], capture_output=True,
                          timeout=30)


class RepliesThatAreNotUtf8(unittest.TestCase):
    def setUp(self):
        self.module = ModuleProcess("hibre-example").__enter__()
        self.module.wait_ready()

    def tearDown(self):
        self.assertIn(self.module.stop(), (0, None))
        self.module.proc.stdout.close()

    def test_an_error_message_with_invalid_utf8_is_printed_with_replacement_characters(self):
        r = cli_bytes(b"call", b"example", b"Bad\xff\xfe")
        self.assertEqual(r.returncode, 3, r.stderr)  # ERROR, not a crash
        out = json.loads(r.stdout.decode("utf-8"))  # strict: valid UTF-8 and JSON
        self.assertEqual(out["status"], "ERROR")
        self.assertEqual(out["exception"], "unknown_service")
        self.assertEqual(out["service"], "Bad" + FFFD + FFFD)
        self.assertIn("'Bad" + FFFD + FFFD + "'", out["message"])
        r.stderr.decode("utf-8")  # what it said on stderr is text too
        self.assertIn(b"ERROR unknown_service", r.stderr)

    def test_the_module_still_answers_afterwards(self):
        cli_bytes(b"call", b"example", b"\xc3(")
        r = cli_bytes(b"call", b"example", b"GetState")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads(r.stdout)["status"], "DONE")
        self.assertIsNone(self.module.proc.poll())


if __name__ == "__main__":
    unittest.main(verbosity=2)
