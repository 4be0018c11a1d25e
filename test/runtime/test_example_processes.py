"""The example module as a process, driven by `hibre call` and friends."""
import json
import time
import unittest

from hibre_proc import ModuleProcess, cli, cli_bg, reply


class ExampleModuleOverLcm(unittest.TestCase):
    def setUp(self):
        self.module = ModuleProcess("hibre-example").__enter__()
        self.module.wait_ready()

    def tearDown(self):
        code = self.module.stop()
        self.module.proc.stdout.close()
        self.assertIn(code, (0, None) if self._outcome.success else (0, None, -9))

    def test_function_answers_done_with_its_output(self):
        r = cli("call", "example", "GetState")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = reply(r)
        self.assertEqual(out["status"], "DONE")
        self.assertEqual(out["output"]["header"]["source"], "example")

    def test_activity_runs_to_done(self):
        t0 = time.time()
        r = cli("call", "example", "MoveTo", '{"target": 0.5, "speed": 1.0}')
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertAlmostEqual(reply(r)["output"]["position"], 0.5)
        self.assertGreater(time.time() - t0, 0.4)  # 50 periods of 10 ms, in real time

    def test_a_new_activity_interrupts_the_running_one(self):
        waiting = cli_bg("call", "example", "Wait", '{"duration_s": 30}', "--timeout", "20")
        time.sleep(0.5)
        r = cli("call", "example", "MoveTo", '{"target": 0.1, "speed": 1.0}')
        self.assertEqual(r.returncode, 0, r.stderr)
        out, err = waiting.communicate(timeout=10)
        self.assertEqual(waiting.returncode, 5, err)
        self.assertEqual(json.loads(out)["status"], "INTERRUPTED")
        self.assertIn("MoveTo", json.loads(out)["message"])

    def test_abort_stops_the_activity(self):
        moving = cli_bg("call", "example", "MoveTo", '{"target": 50, "speed": 1}', "--timeout", "20")
        time.sleep(0.5)
        st = json.loads(cli("status", "--once", "--json").stdout)
        acts = [a for m in st if m["module"] == "example" for a in m["activities"]]
        self.assertEqual([a["service"] for a in acts], ["MoveTo"])
        r = cli("call", "example", "Abort", '{"service": "MoveTo"}')
        self.assertEqual(r.returncode, 0, r.stderr)
        out, err = moving.communicate(timeout=10)
        self.assertEqual(moving.returncode, 5, err)
        self.assertIn("aborted", json.loads(out)["message"])
        # The end state: at rest, short of the target.
        state = reply(cli("call", "example", "GetState"))["output"]
        self.assertEqual(state["velocity"], 0.0)
        self.assertLess(state["position"], 5.0)

    def test_bad_json_and_wrong_field_types_are_usage_errors(self):
        r = cli("call", "example", "MoveTo", '{"target": ')
        self.assertEqual(r.returncode, 2)
        self.assertIn("not valid JSON", r.stderr)
        r = cli("call", "example", "MoveTo", '{"target": "far"}')
        self.assertEqual(r.returncode, 2)
        self.assertIn("target", r.stderr)
        r = cli("call", "example", "MoveTo", '{"tagret": 1}')
        self.assertEqual(r.returncode, 2)
        self.assertIn("tagret", r.stderr)

    def test_unknown_service_and_invalid_values_are_errors_from_the_module(self):
        r = cli("call", "example", "Teleport")
        self.assertEqual(r.returncode, 3)
        self.assertIn("unknown_service", r.stderr)
        r = cli("call", "example", "MoveTo", '{"target": 1, "speed": -1}')
        self.assertEqual(r.returncode, 3)
        self.assertIn("invalid_argument", r.stderr)
        r = cli("call", "example", "MoveTo", '{"target": 1000, "speed": 1}')
        self.assertEqual(r.returncode, 3)
        self.assertEqual(reply(r)["exception"], "too_far")

    def test_a_message_of_the_wrong_type_on_the_request_channel_is_counted(self):
        for _ in range(3):
            r = cli("publish", "HIBRE/example/request", "example_move_t", '{"target": 1}')
            self.assertEqual(r.returncode, 0, r.stderr)
        time.sleep(0.3)
        st = [m for m in json.loads(cli("status", "--once", "--json").stdout)
              if m["module"] == "example"]
        self.assertEqual(len(st), 1)
        self.assertGreaterEqual(st[0]["undecodable"], 1)  # UDP may drop, never add
        self.assertEqual(cli("call", "example", "GetState").returncode, 0)

    def test_parameters_are_validated(self):
        r = cli("call", "example", "SetParameter", '{"name": "speed_limit", "value_json": "-3"}')
        self.assertEqual(r.returncode, 3)
        r = cli("call", "example", "SetParameter", '{"name": "speed_limit", "value_json": "0.2"}')
        self.assertEqual(r.returncode, 0, r.stderr)
        r = cli("call", "example", "MoveTo", '{"target": 1, "speed": 0.5}')
        self.assertEqual(r.returncode, 3)

    def test_list_shows_services_with_their_fields(self):
        r = cli("list", "example")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("MoveTo [activity]", r.stdout)
        self.assertIn("double speed", r.stdout)
        self.assertIn("too_far", r.stdout)

    def test_watch_decodes_a_poster(self):
        r = cli("watch", "HIBRE/example/state", "-n", "3", "--timeout", "5")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = [json.loads(l) for l in r.stdout.splitlines()]
        self.assertEqual(len(lines), 3)
        self.assertEqual(lines[0]["type"], "hibre.example_state_t")
        seqs = [l["value"]["header"]["sequence"] for l in lines]
        self.assertEqual(seqs, sorted(seqs))


class ModuleDeathAndAbsence(unittest.TestCase):
    def test_killing_the_module_during_an_activity_ends_the_call_with_timeout(self):
        with ModuleProcess("hibre-example") as m:
            m.wait_ready()
            moving = cli_bg("call", "example", "MoveTo", '{"target": 50, "speed": 1}',
                            "--timeout", "3", "-v")
            time.sleep(0.8)
            m.kill()
            t0 = time.time()
            out, err = moving.communicate(timeout=10)
            self.assertEqual(moving.returncode, 4, err)
            self.assertIn("ACCEPTED", err)
            # Ended by its 3 s timeout, not hung (loose: a loaded machine).
            self.assertLess(time.time() - t0, 9.0)

    def test_a_call_to_no_module_times_out(self):
        t0 = time.time()
        r = cli("call", "nobody", "GetState", "--timeout", "1")
        self.assertEqual(r.returncode, 4)
        self.assertLess(time.time() - t0, 8.0)  # its 1 s timeout, not a hang

    def test_status_once_with_no_module_fails(self):
        self.assertEqual(cli("status", "--once", "--wait", "0.3").returncode, 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
