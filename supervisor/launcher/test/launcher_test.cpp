// The launcher on real processes: sleep, true, false and small shell scripts.
// The oracle is the kernel (/proc, kill(pid, 0)), not the launcher's own view.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>

#include "launcher/launcher.hpp"
#include "process_helpers.hpp"

namespace hibre::launcher {
namespace {

using namespace std::chrono_literals;
using test::poll_for;
using test::process_running;
using test::spec;
using test::TempDir;

const Event* find(const std::vector<Event>& events, Event::Kind kind) {
  for (const auto& e : events)
    if (e.kind == kind) return &e;
  return nullptr;
}

TEST(Launcher, TrueExitsWithZero) {
  Launcher l;
  const pid_t pid = l.start(spec("t", {"true"}));
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "t", seen));
  const Event* e = find(seen, Event::Kind::exited);
  EXPECT_EQ(e->pid, pid);
  EXPECT_EQ(*e->status, ExitStatus::exited(0));
  EXPECT_FALSE(e->expected);
  EXPECT_FALSE(e->will_restart);
  EXPECT_EQ(l.info("t").state, ProcessState::exited);
  EXPECT_FALSE(process_running(pid));
  EXPECT_FALSE(l.any_active());
}

TEST(Launcher, FalseExitsWithOne) {
  Launcher l;
  l.start(spec("f", {"false"}));
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "f", seen));
  EXPECT_EQ(*find(seen, Event::Kind::exited)->status, ExitStatus::exited(1));
  EXPECT_EQ(*l.info("f").last_exit, ExitStatus::exited(1));
}

TEST(Launcher, PollDoesNotBlockAndSleepRuns) {
  Launcher l;
  const pid_t pid = l.start(spec("s", {"sleep", "100"}));
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(l.poll().empty());
  // Not blocked on the child (it sleeps 100 s); loose for a loaded machine.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_TRUE(process_running(pid));
  EXPECT_EQ(l.info("s").state, ProcessState::running);
  EXPECT_EQ(getpgid(pid), pid) << "each child leads its own process group";
}

TEST(Launcher, StopSendsSigtermFirst) {
  Launcher l;
  const pid_t pid = l.start(spec("s", {"sleep", "100"}));
  l.request_stop("s");
  EXPECT_EQ(l.info("s").state, ProcessState::stopping);
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "s", seen));
  const Event* e = find(seen, Event::Kind::exited);
  EXPECT_EQ(*e->status, ExitStatus::killed(SIGTERM));
  EXPECT_TRUE(e->expected);
  EXPECT_EQ(find(seen, Event::Kind::killed), nullptr) << "no SIGKILL needed";
  EXPECT_EQ(l.info("s").state, ProcessState::stopped);
  EXPECT_FALSE(process_running(pid));
}

TEST(Launcher, ProcessIgnoringSigtermIsKilledAfterTheGrace) {
  TempDir dir;
  Launcher l;
  ProcessSpec s = spec("stubborn", {dir.script("stubborn.sh", "trap '' TERM; sleep 100")});
  s.stop_grace = 200ms;
  const pid_t pid = l.start(s);
  // Let the shell reach its trap and start sleep (which inherits the ignored TERM).
  ASSERT_TRUE(test::wait_until([&] { return test::group_members(pid).size() == 2; }));
  const std::vector<pid_t> members = test::group_members(pid);

  const auto t0 = Launcher::Clock::now();
  l.request_stop("stubborn", t0);
  std::vector<Event> seen;
  // Before the grace deadline, SIGTERM alone must not have ended it.
  ASSERT_FALSE(test::poll_for_at(l, t0 + 199ms, Event::Kind::exited, "stubborn", seen, 150ms));
  EXPECT_EQ(find(seen, Event::Kind::killed), nullptr);
  ASSERT_TRUE(test::poll_for_at(l, t0 + 200ms, Event::Kind::exited, "stubborn", seen));
  ASSERT_NE(find(seen, Event::Kind::killed), nullptr);
  EXPECT_EQ(*find(seen, Event::Kind::exited)->status, ExitStatus::killed(SIGKILL));
  for (pid_t m : members) EXPECT_TRUE(test::wait_until([&] { return !process_running(m); }));
}

TEST(Launcher, BlockingStopWaitsForTheGraceThenKills) {
  TempDir dir;
  Launcher l;
  ProcessSpec s = spec("stubborn", {dir.script("stubborn.sh", "trap '' TERM; sleep 100")});
  s.stop_grace = 150ms;
  const pid_t pid = l.start(s);
  ASSERT_TRUE(test::wait_until([&] { return test::group_members(pid).size() == 2; }));
  const auto t0 = std::chrono::steady_clock::now();
  l.stop("stubborn");
  const auto took = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(took, 150ms);
  // Killed, not waited out: the child would sleep 100 s. The bound is loose
  // on purpose (a loaded 2-core machine can deschedule the test for seconds).
  EXPECT_LT(took, 30s);
  EXPECT_EQ(l.info("stubborn").state, ProcessState::stopped);
  EXPECT_TRUE(test::group_members(pid).empty());
  std::vector<Event> events = l.poll();  // what stop() saw is reported by the next poll
  ASSERT_NE(find(events, Event::Kind::killed), nullptr);
  ASSERT_NE(find(events, Event::Kind::exited), nullptr);
}

TEST(Launcher, ChildKilledBySignalIsReportedAsSuch) {
  Launcher l;
  const pid_t pid = l.start(spec("s", {"sleep", "100"}));
  ASSERT_EQ(kill(pid, SIGUSR1), 0);
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "s", seen));
  const Event* e = find(seen, Event::Kind::exited);
  EXPECT_TRUE(e->status->signaled);
  EXPECT_EQ(e->status->signal, SIGUSR1);
  EXPECT_FALSE(e->expected);
  EXPECT_NE(e->message.find("SIGUSR1"), std::string::npos) << e->message;
}

TEST(Launcher, OutputEnvironmentAndWorkingDirectory) {
  TempDir dir;
  Launcher l;
  ProcessSpec s = spec("sh", {"/bin/sh", "-c",
                              "echo to-stdout; echo to-stderr >&2; echo \"var=$HIBRE_T\"; "
                              "echo \"home=$HOME\"; pwd; read x || echo stdin-empty"});
  s.env = {{"HIBRE_T", "forty two"}, {"HOME", "/nowhere"}};
  s.working_dir = dir.path();
  s.output_path = dir.file("sh.out");
  l.start(s);
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "sh", seen));
  const std::string out = test::read_file(s.output_path);
  for (const std::string& want :
       std::vector<std::string>{"to-stdout\n", "to-stderr\n", "var=forty two\n", "home=/nowhere\n",
                                dir.path() + "\n", "stdin-empty\n"})
    EXPECT_NE(out.find(want), std::string::npos) << "missing '" << want << "' in:\n" << out;
  EXPECT_EQ(*find(seen, Event::Kind::exited)->status, ExitStatus::exited(0));
}

TEST(Launcher, OutputOfRestartsIsAppended) {
  TempDir dir;
  Launcher l;
  ProcessSpec s = spec("e", {"/bin/sh", "-c", "echo run"});
  s.output_path = dir.file("e.out");
  l.start(s);
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "e", seen));
  l.start(s);  // the same name again, once ended
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "e", seen));
  const std::string out = test::read_file(s.output_path);
  EXPECT_NE(out.find("run\n"), out.rfind("run\n")) << out;
}

TEST(Launcher, ChildStartsWithDefaultSignalsAndNoLeakedDescriptors) {
  TempDir dir;
  // The launcher's own process ignores SIGTERM and blocks SIGUSR1 and holds a
  // descriptor without O_CLOEXEC; none of it may reach the child.
  struct sigaction ignore{}, old_term{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGTERM, &ignore, &old_term);
  sigset_t block, old_mask;
  sigemptyset(&block);
  sigaddset(&block, SIGUSR1);
  sigprocmask(SIG_BLOCK, &block, &old_mask);
  const int leaked = open("/dev/null", O_RDONLY);
  ASSERT_GE(leaked, 3);

  Launcher l;
  ProcessSpec s = spec("fds", {"/bin/sh", "-c", "ls /proc/$$/fd; sleep 100"});
  s.output_path = dir.file("fds.out");
  const pid_t pid = l.start(s);
  ASSERT_TRUE(test::wait_until([&] { return test::group_members(pid).size() == 2; }));
  const std::string fds = test::read_file(s.output_path);
  l.request_stop("fds");
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for(l, Event::Kind::exited, "fds", seen));

  close(leaked);
  sigprocmask(SIG_SETMASK, &old_mask, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  EXPECT_EQ(*find(seen, Event::Kind::exited)->status, ExitStatus::killed(SIGTERM));
  EXPECT_EQ(fds.find("\n" + std::to_string(leaked) + "\n"), std::string::npos) << fds;
}

TEST(Launcher, FailedStartsAreErrorsNamingThePath) {
  TempDir dir;
  Launcher l;
  auto message = [&](const ProcessSpec& s) -> std::string {
    try {
      l.start(s);
    } catch (const LaunchError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string missing = dir.file("no-such-module");
  std::string m = message(spec("m", {missing}));
  EXPECT_NE(m.find(missing), std::string::npos) << m;
  EXPECT_NE(m.find("'m'"), std::string::npos) << m;

  const std::string plain = dir.file("not-executable");
  std::ofstream(plain) << "#!/bin/sh\n";
  m = message(spec("n", {plain}));
  EXPECT_NE(m.find(plain), std::string::npos) << m;
  EXPECT_NE(m.find("not executable"), std::string::npos) << m;

  m = message(spec("d", {dir.path()}));
  EXPECT_NE(m.find("is a directory"), std::string::npos) << m;

  m = message(spec("p", {"hibre-no-such-binary-anywhere"}));
  EXPECT_NE(m.find("hibre-no-such-binary-anywhere: not found in PATH"), std::string::npos) << m;

  m = message(spec("empty", {}));
  EXPECT_NE(m.find("argv is empty"), std::string::npos) << m;

  ProcessSpec wd = spec("w", {"true"});
  wd.working_dir = dir.file("no-such-dir");
  m = message(wd);
  EXPECT_NE(m.find(wd.working_dir), std::string::npos) << m;

  ProcessSpec out = spec("o", {"true"});
  out.output_path = dir.file("no-such-dir/o.out");
  m = message(out);
  EXPECT_NE(m.find(out.output_path), std::string::npos) << m;

  // exec itself fails (an executable file with a bad interpreter): known
  // before start() returns, not as a mysterious exit 127 later.
  const std::string bad_interp = dir.script("bad.sh", "");
  std::ofstream(bad_interp) << "#!/no/such/interpreter\n";
  m = message(spec("i", {bad_interp}));
  EXPECT_NE(m.find("exec " + bad_interp), std::string::npos) << m;

  EXPECT_FALSE(l.has("m"));
  EXPECT_FALSE(l.has("i"));
  EXPECT_FALSE(l.any_active());
}

TEST(Launcher, ANameCannotRunTwice) {
  Launcher l;
  l.start(spec("s", {"sleep", "100"}));
  EXPECT_THROW(l.start(spec("s", {"sleep", "100"})), LaunchError);
  EXPECT_THROW(l.info("unknown"), LaunchError);
  EXPECT_THROW(l.request_stop("unknown"), LaunchError);
}

}  // namespace
}  // namespace hibre::launcher
