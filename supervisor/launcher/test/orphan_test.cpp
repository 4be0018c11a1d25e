// No process outlives the launcher: not its children, not their children,
// not the guardian; whether the launcher is destroyed normally or its process
// dies (SIGKILL, SIGTERM, a crash, Ctrl-C). The oracle is /proc.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <memory>

#include "launcher/launcher.hpp"
#include "process_helpers.hpp"

namespace hibre::launcher {
namespace {

using namespace std::chrono_literals;
using test::group_members;
using test::spec;
using test::wait_until;

// Starts the three kinds of children whose leftovers are hardest to clean:
// a plain sleep, a shell with a background grandchild, and a shell that
// ignores SIGTERM (its sleep inherits that). Returns their process groups
// once every member is running.
std::vector<pid_t> start_hard_cases(Launcher& l, const test::TempDir& dir) {
  std::vector<pid_t> groups;
  groups.push_back(l.start(spec("sleep", {"sleep", "100"})));
  groups.push_back(l.start(spec("forks", {dir.script("forks.sh", "sleep 100 & sleep 100")})));
  ProcessSpec stubborn = spec("stubborn", {dir.script("stubborn.sh", "trap '' TERM; sleep 100")});
  stubborn.stop_grace = 100ms;
  groups.push_back(l.start(stubborn));
  const std::vector<size_t> sizes{1, 3, 2};
  for (size_t i = 0; i < groups.size(); ++i) {
    if (!wait_until([&] { return group_members(groups[i]).size() == sizes[i]; })) return {};
  }
  return groups;
}

TEST(NoOrphans, DestructorLeavesNothing) {
  test::TempDir dir;
  std::vector<pid_t> groups;
  pid_t guardian = -1;
  {
    Launcher l;
    guardian = l.guardian_pid();
    groups = start_hard_cases(l, dir);
    ASSERT_EQ(groups.size(), 3u);
    EXPECT_TRUE(test::process_running(guardian));
  }
  for (pid_t g : groups) EXPECT_TRUE(group_members(g).empty()) << "group " << g;
  EXPECT_FALSE(test::process_running(guardian));
  EXPECT_NE(kill(guardian, 0), 0) << "the guardian is reaped, not a zombie";
}

TEST(NoOrphans, AChildsLeftoversDieWithIt) {
  test::TempDir dir;
  Launcher l;
  const pid_t pid = l.start(spec("leaves", {dir.script("leaves.sh", "sleep 100 & exit 4")}));
  std::vector<Event> seen;
  ASSERT_TRUE(test::poll_for(l, Event::Kind::exited, "leaves", seen));
  EXPECT_EQ(*seen.back().status, ExitStatus::exited(4));
  EXPECT_TRUE(wait_until([&] { return group_members(pid).empty(); }));
}

// How the launcher's process dies, and how the signal is delivered.
struct Death {
  const char* name;
  int signal;
  bool to_group;  // like a terminal's Ctrl-C: to the whole foreground group
};

class NoOrphansWhenTheLauncherDies : public ::testing::TestWithParam<Death> {};

TEST_P(NoOrphansWhenTheLauncherDies, EveryDescendantIsKilled) {
  const Death death = GetParam();
  // Orphans come to this process rather than to init, so that we can reap
  // them and tell a killed process from a zombie nobody reaps.
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  test::TempDir dir;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t helper = fork();
  ASSERT_GE(helper, 0);
  if (helper == 0) {
    // The helper plays the supervisor: it owns a launcher and then dies.
    close(fds[0]);
    setpgid(0, 0);
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    auto* l = new Launcher();  // never destroyed: the process dies first
    std::vector<pid_t> pids = start_hard_cases(*l, dir);
    pids.push_back(l->guardian_pid());
    const int count = pids.size() == 4 ? 4 : 0;
    if (write(fds[1], &count, sizeof count) != sizeof count) _exit(1);
    if (count && write(fds[1], pids.data(), sizeof(pid_t) * 4) != sizeof(pid_t) * 4) _exit(1);
    // The signal's default action, even under a sanitizer that catches SIGSEGV.
    signal(death.signal, SIG_DFL);
    for (;;) pause();
  }
  close(fds[1]);
  int count = 0;
  ASSERT_EQ(read(fds[0], &count, sizeof count), static_cast<ssize_t>(sizeof count));
  ASSERT_EQ(count, 4) << "the helper could not start its children";
  std::vector<pid_t> pids(4);
  ASSERT_EQ(read(fds[0], pids.data(), sizeof(pid_t) * 4), static_cast<ssize_t>(sizeof(pid_t) * 4));
  close(fds[0]);
  const pid_t guardian = pids.back();
  pids.pop_back();
  for (pid_t g : pids) ASSERT_FALSE(group_members(g).empty());

  ASSERT_EQ(kill(death.to_group ? -helper : helper, death.signal), 0);
  int status = 0;
  ASSERT_EQ(waitpid(helper, &status, 0), helper);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), death.signal);

  const bool all_gone = wait_until(
      [&] {
        for (pid_t g : pids)
          if (!group_members(g).empty()) return false;
        return !test::process_running(guardian);
      },
      3000ms, /*reap_any=*/true);
  for (pid_t g : pids) EXPECT_TRUE(group_members(g).empty()) << death.name << ": group " << g;
  EXPECT_TRUE(all_gone) << death.name;
  EXPECT_FALSE(test::process_running(guardian)) << death.name << ": the guardian lingers";
}

INSTANTIATE_TEST_SUITE_P(Deaths, NoOrphansWhenTheLauncherDies,
                         ::testing::Values(Death{"SIGKILL", SIGKILL, false},
                                           Death{"SIGTERM", SIGTERM, false},
                                           Death{"crash", SIGSEGV, false},
                                           Death{"CtrlC", SIGINT, true}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace hibre::launcher
