// Restarts with back-off, on real processes. poll() is given a fake time so
// that the back-off is checked exactly (not before the delay, at the delay)
// without waiting for it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include "launcher/launcher.hpp"
#include "process_helpers.hpp"

namespace hibre::launcher {
namespace {

using namespace std::chrono_literals;
using test::poll_for_at;
using test::spec;
using Kind = Event::Kind;

std::vector<Kind> kinds(const std::vector<Event>& events) {
  std::vector<Kind> out;
  for (const auto& e : events) out.push_back(e.kind);
  return out;
}

ProcessSpec restarting(const std::string& name, std::vector<std::string> argv,
                       RestartPolicy::When when, int max_restarts) {
  ProcessSpec s = spec(name, std::move(argv));
  s.restart.when = when;
  s.restart.max_restarts = max_restarts;
  s.restart.initial_delay = 50ms;
  s.restart.factor = 2.0;
  s.restart.max_delay = 150ms;
  return s;
}

TEST(Restart, ExponentialBackOffThenGiveUp) {
  Launcher l;
  pid_t pid = l.start(restarting("f", {"false"}, RestartPolicy::When::on_failure, 3));
  auto t = Launcher::Clock::now();
  for (int k = 0; k < 3; ++k) {
    std::vector<Event> seen;
    ASSERT_TRUE(poll_for_at(l, t, Kind::exited, "f", seen));
    ASSERT_EQ(kinds(seen), (std::vector<Kind>{Kind::exited, Kind::restart_scheduled}));
    EXPECT_TRUE(seen[0].will_restart);
    EXPECT_EQ(seen[0].pid, pid);
    const auto expected_delay = std::min(50ms * (1 << k), std::chrono::milliseconds(150));
    EXPECT_EQ(seen[1].delay, expected_delay) << "restart " << k;
    EXPECT_EQ(l.info("f").state, ProcessState::waiting_to_restart);

    EXPECT_TRUE(l.poll(t + expected_delay - 1ms).empty()) << "restarted before its delay";
    const std::vector<Event> restarted = l.poll(t + expected_delay);
    ASSERT_EQ(kinds(restarted), std::vector<Kind>{Kind::restarted});
    EXPECT_NE(restarted[0].pid, pid);
    pid = restarted[0].pid;
    EXPECT_EQ(l.info("f").restarts, k + 1);
    t += expected_delay;
  }
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for_at(l, t, Kind::exited, "f", seen));
  ASSERT_EQ(kinds(seen), (std::vector<Kind>{Kind::exited, Kind::gave_up}));
  EXPECT_FALSE(seen[0].will_restart);
  EXPECT_EQ(l.info("f").state, ProcessState::failed);
  EXPECT_TRUE(l.poll(t + 10s).empty());
  EXPECT_FALSE(l.any_active());
}

TEST(Restart, OnFailureDoesNotRestartASuccess) {
  Launcher l;
  l.start(restarting("t", {"true"}, RestartPolicy::When::on_failure, 3));
  std::vector<Event> seen;
  ASSERT_TRUE(test::poll_for(l, Kind::exited, "t", seen));
  EXPECT_EQ(kinds(seen), std::vector<Kind>{Kind::exited});
  EXPECT_EQ(l.info("t").state, ProcessState::exited);
}

TEST(Restart, NeverMeansNever) {
  Launcher l;
  l.start(restarting("f", {"false"}, RestartPolicy::When::never, 3));
  std::vector<Event> seen;
  ASSERT_TRUE(test::poll_for(l, Kind::exited, "f", seen));
  EXPECT_TRUE(l.poll(Launcher::Clock::now() + 1h).empty());
  EXPECT_EQ(kinds(seen), std::vector<Kind>{Kind::exited});
}

TEST(Restart, AlwaysRestartsASuccessAndStopCancelsTheRestart) {
  Launcher l;
  l.start(restarting("t", {"true"}, RestartPolicy::When::always, 5));
  const auto t = Launcher::Clock::now();
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for_at(l, t, Kind::restart_scheduled, "t", seen));
  l.request_stop("t", t);
  EXPECT_EQ(l.info("t").state, ProcessState::stopped);
  EXPECT_TRUE(l.poll(t + 1h).empty());
}

TEST(Restart, StoppedProcessIsNotRestarted) {
  Launcher l;
  l.start(restarting("s", {"sleep", "100"}, RestartPolicy::When::always, 5));
  l.request_stop("s");
  std::vector<Event> seen;
  ASSERT_TRUE(test::poll_for(l, Kind::exited, "s", seen));
  EXPECT_TRUE(seen.back().expected);
  EXPECT_TRUE(l.poll(Launcher::Clock::now() + 1h).empty());
  EXPECT_EQ(l.info("s").state, ProcessState::stopped);
}

TEST(Restart, KilledModuleIsRestartedUnderOnFailure) {
  Launcher l;
  const pid_t first =
      l.start(restarting("s", {"sleep", "100"}, RestartPolicy::When::on_failure, 1));
  ASSERT_EQ(kill(first, SIGKILL), 0);
  const auto t = Launcher::Clock::now();
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for_at(l, t, Kind::exited, "s", seen));
  EXPECT_EQ(*seen[0].status, ExitStatus::killed(SIGKILL));
  const std::vector<Event> restarted = l.poll(t + 50ms);
  ASSERT_EQ(kinds(restarted), std::vector<Kind>{Kind::restarted});
  EXPECT_TRUE(test::process_running(restarted[0].pid));
  EXPECT_FALSE(test::process_running(first));
}

TEST(Restart, ARestartThatCannotStartIsReportedAndCounted) {
  test::TempDir dir;
  const std::string binary = dir.script("vanishing.sh", "exit 3");
  Launcher l;
  l.start(restarting("v", {binary}, RestartPolicy::When::on_failure, 2));
  auto t = Launcher::Clock::now();
  std::vector<Event> seen;
  ASSERT_TRUE(poll_for_at(l, t, Kind::exited, "v", seen));
  ASSERT_EQ(std::remove(binary.c_str()), 0);

  std::vector<Event> first = l.poll(t + 50ms);
  ASSERT_EQ(kinds(first), (std::vector<Kind>{Kind::restart_failed, Kind::restart_scheduled}));
  EXPECT_NE(first[0].message.find(binary), std::string::npos) << first[0].message;
  EXPECT_EQ(first[1].delay, 100ms);
  std::vector<Event> second = l.poll(t + 150ms);
  ASSERT_EQ(kinds(second), (std::vector<Kind>{Kind::restart_failed, Kind::gave_up}));
  EXPECT_EQ(l.info("v").state, ProcessState::failed);
  EXPECT_EQ(l.info("v").restarts, 2);
}

}  // namespace
}  // namespace hibre::launcher
