// The restart policy and exit status on their own (no processes).
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>

#include "launcher/launch_error.hpp"
#include "launcher/restart_policy.hpp"

namespace hibre::launcher {
namespace {

using std::chrono::milliseconds;

TEST(RestartPolicy, WhenDecidesOnTheExit) {
  RestartPolicy p;
  const ExitStatus ok = ExitStatus::exited(0), bad = ExitStatus::exited(2),
                   killed = ExitStatus::killed(SIGSEGV);
  p.when = RestartPolicy::When::never;
  EXPECT_FALSE(p.wants_restart(ok));
  EXPECT_FALSE(p.wants_restart(bad));
  EXPECT_FALSE(p.wants_restart(killed));
  p.when = RestartPolicy::When::on_failure;
  EXPECT_FALSE(p.wants_restart(ok));
  EXPECT_TRUE(p.wants_restart(bad));
  EXPECT_TRUE(p.wants_restart(killed));
  p.when = RestartPolicy::When::always;
  EXPECT_TRUE(p.wants_restart(ok));
  EXPECT_TRUE(p.wants_restart(bad));
}

TEST(RestartPolicy, DelayGrowsGeometricallyUpToTheCap) {
  RestartPolicy p;
  p.initial_delay = milliseconds(300);
  p.factor = 1.5;
  p.max_delay = milliseconds(2000);
  for (int k = 0; k < 40; ++k) {
    const double expected = std::min(300.0 * std::pow(1.5, k), 2000.0);
    EXPECT_NEAR(static_cast<double>(p.delay_before(k).count()), expected, 0.5) << "k=" << k;
  }
  // A huge index must saturate, not overflow.
  EXPECT_EQ(p.delay_before(100000), milliseconds(2000));
  p.factor = 1.0;
  EXPECT_EQ(p.delay_before(7), milliseconds(300));
}

TEST(RestartPolicy, ValidateRefusesNonsense) {
  RestartPolicy p;
  EXPECT_NO_THROW(p.validate());
  auto bad = [](auto change) {
    RestartPolicy q;
    change(q);
    EXPECT_THROW(q.validate(), LaunchError);
  };
  bad([](RestartPolicy& q) { q.max_restarts = -1; });
  bad([](RestartPolicy& q) { q.initial_delay = milliseconds(-5); });
  bad([](RestartPolicy& q) { q.max_delay = milliseconds(100); });  // < initial 500
  bad([](RestartPolicy& q) { q.factor = 0.5; });
  bad([](RestartPolicy& q) { q.factor = std::nan(""); });
  bad([](RestartPolicy& q) { q.factor = INFINITY; });
}

TEST(ExitStatus, Describe) {
  EXPECT_EQ(ExitStatus::exited(0).describe(), "exited with code 0");
  EXPECT_EQ(ExitStatus::exited(3).describe(), "exited with code 3");
  EXPECT_EQ(ExitStatus::killed(SIGKILL).describe(), "killed by signal 9 (SIGKILL)");
  EXPECT_EQ(ExitStatus::killed(SIGTERM).describe(), "killed by signal 15 (SIGTERM)");
  EXPECT_TRUE(ExitStatus::exited(0).success());
  EXPECT_FALSE(ExitStatus::exited(1).success());
  EXPECT_FALSE(ExitStatus::killed(SIGTERM).success());
}

}  // namespace
}  // namespace hibre::launcher
