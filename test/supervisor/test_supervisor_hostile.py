"""The supervisor under a hostile user and a faulty machine (issue 9): text
that is not UTF-8, a disk that fills up, two runs on one folder, the
supervisor itself stopped (SIGSTOP) mid-run."""
import json
import os
import shutil
import signal
import subprocess
import time
import unittest

import lcmlog
from supervisor_proc import SUPERVISOR, SOURCE, Run, env, run, square_mission, summary
from test_supervisor_failures import GOOD, Tmp

FFFD = "\ufffd"


class NotUtf8(Tmp):
    def test_a_mission_file_named_in_bytes_that_are_not_utf8_gets_a_whole_summary(self):
        # The mission's name (its file's stem) and path reach summary.json:
        # nlohmann refuses invalid UTF-8 (type_error.316), which once left a
        # 0-byte summary and exit 1.
        mission = os.path.join(os.fsencode(self.tmp), b"good-\xff\xfe.yaml")
        with open(mission, "w") as f:
            f.write(GOOD)
        out = self.path("out")
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 0, err)
        s = summary(out)  # valid JSON, or this raises
        self.assertEqual(s["outcome"], "reached")
        self.assertEqual(s["mission"], "good-" + FFFD + FFFD)

    def test_a_world_of_random_bytes_is_refused_before_anything_starts(self):
        world = self.path("w.yaml")
        with open(world, "wb") as f:
            f.write(os.urandom(4096))
        out = self.path("out")
        code, err = run("fig05", "--world", world, "--out", out)
        self.assertEqual(code, 2, err)
        self.assertIn(world, err)
        self.assertNotIn("started", err)
        self.assertFalse(os.path.exists(out))
        err.encode("utf-8")  # what it printed is text


class FullDisk(Tmp):
    def test_a_run_whose_log_cannot_be_written_is_no_success(self):
        # A 5 MB tmpfs in a mount namespace of the run's own; the run's folder
        # is copied out before the namespace (and its mount) goes.
        disk, copy = self.path("disk"), self.path("copy")
        os.mkdir(disk)
        script = ('mount -t tmpfs -o size=5m hibre-test "$1" || exit 99; '
                  '"$2" run drive-square --out "$1/run" --no-progress; rc=$?; '
                  'cp -a "$1/run" "$3"; exit $rc')
        unshare = ["unshare", "-m"] if os.getuid() == 0 else ["unshare", "-rm"]
        p = subprocess.run([*unshare, "sh", "-c", script, "sh", disk, SUPERVISOR, copy],
                           capture_output=True, text=True, env=env(), timeout=240)
        err = p.stderr
        self.assertNotEqual(p.returncode, 99, "cannot mount a tmpfs: " + err)
        self.assertEqual(p.returncode, 1, err)
        self.assertNotIn("SUCCESS", err)
        self.assertIn("ERROR: the log is incomplete: writing it failed (No space left on device)",
                      err)
        # The log is readable to its very end: cut back to its last whole message.
        events = lcmlog.read_events(os.path.join(copy, "run.lcmlog"))
        self.assertGreater(len(events), 100)
        path = os.path.join(copy, "summary.json")
        self.assertFalse(os.path.exists(path + ".tmp"))
        if os.path.exists(path):  # whole, or absent
            s = summary(copy)
            self.assertFalse(s["success"])
            self.assertFalse(s["log"]["complete"])
            self.assertEqual(s["log"]["events"], len(events))
            self.assertGreater(s["log"]["lost"], 0)
            self.assertTrue(any("the log is incomplete" in f for f in s["failed_criteria"]))
        else:
            self.assertIn("ERROR: the summary is lost", err)


class OneFolderTwoRuns(Tmp):
    def test_a_folder_in_use_is_refused_and_the_first_run_is_unharmed(self):
        mission = square_mission(self.path("m.yaml"), sides=4)
        out = self.path("out")
        first = Run(mission, "--out", out)
        first.wait_line("the mission starts")
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 2, err)
        self.assertIn("is in use by another run", err)
        self.assertNotIn("started", err)
        self.assertEqual(first.wait(), 0, first.text())
        s = summary(out)
        self.assertEqual(len(lcmlog.read_events(os.path.join(out, "run.lcmlog"))),
                         s["log"]["events"])
        for m in s["modules"]:
            with open(os.path.join(out, m["log"])) as f:
                starts = [l for l in f if l.startswith("# hibre-launcher:") and "start" in l]
            self.assertLessEqual(len(starts), 1, m["name"])

    def test_a_folder_with_a_finished_run_is_refused_unless_forced(self):
        mission = self.write("good.yaml", GOOD)
        out = self.path("out")
        self.assertEqual(run(mission, "--out", out)[0], 0)
        pids = [p for m in summary(out)["modules"] for p in m["pids"]]
        code, err = run(mission, "--out", out)
        self.assertEqual(code, 2, err)
        self.assertIn("already holds files", err)
        self.assertIn("--force", err)
        self.assertEqual([p for m in summary(out)["modules"] for p in m["pids"]], pids)
        with open(os.path.join(out, "old-notes.txt"), "w") as f:
            f.write("from the first run\n")
        code, err = run(mission, "--out", out, "--force")
        self.assertEqual(code, 0, err)
        self.assertFalse(os.path.exists(os.path.join(out, "old-notes.txt")), "emptied first")
        self.assertNotEqual([p for m in summary(out)["modules"] for p in m["pids"]], pids)

    def test_force_never_empties_a_folder_that_is_not_a_run(self):
        out = self.path("home")
        os.mkdir(out)
        self.write("home/thesis.tex", "years of work\n")
        code, err = run(self.write("good.yaml", GOOD), "--out", out, "--force")
        self.assertEqual(code, 2, err)
        self.assertIn("not emptied", err)
        self.assertTrue(os.path.exists(os.path.join(out, "thesis.tex")))


class StoppedSupervisor(Tmp):
    def test_a_supervisor_paused_for_5_s_kills_no_healthy_module(self):
        mission = square_mission(self.path("m.yaml"), sides=4)
        out = self.path("out")
        r = Run(mission, "--out", out)
        r.wait_line("task side-1:")
        r.signal(signal.SIGSTOP)
        time.sleep(5)  # the fault under test, not a wait for an outcome
        r.signal(signal.SIGCONT)
        code = r.wait()
        text = r.text()
        self.assertNotIn("declared dead", text)
        self.assertNotIn("SIGKILL", text)
        self.assertNotIn("no final reply", text)
        s = summary(out)
        self.assertNotEqual(s["outcome"], "module_failed", text)
        for m in s["modules"]:
            self.assertEqual(m["restarts"], 0, m)
            self.assertNotIn("signal 9", m["last_exit"], m)
        self.assertIn(code, (0, 1), text)

    def test_a_supervisor_paused_for_3_s_mid_fig05_still_reaches_the_goal(self):
        # While it was stopped, its socket overflowed and the servo's final
        # DONE was lost; the client resent the request only until ACCEPTED,
        # so nothing asked for the DONE again and the run ended in a
        # timeout. Now it re-asks, slowly, until the final reply comes.
        out = self.path("out")
        r = Run("fig05", "--out", out)
        r.wait_line("task go-to-object:")
        r.signal(signal.SIGSTOP)
        time.sleep(3)  # the fault under test, not a wait for an outcome
        r.signal(signal.SIGCONT)
        code = r.wait()
        text = r.text()
        s = summary(out)
        self.assertEqual(s["outcome"], "reached", text)
        self.assertEqual(code, 0, text)
        self.assertNotIn("no final reply", text)
        self.assertEqual([t["outcome"] for t in s["tasks"]], ["done", "done"], s["tasks"])
        for m in s["modules"]:
            self.assertEqual(m["restarts"], 0, m)


if __name__ == "__main__":
    unittest.main(verbosity=2)
