// The wall-clock task is scheduled on the monotonic clock: a step of the wall
// clock (NTP, a user setting the date) neither stalls nor bursts periods. The
// module's clocks are replaced by two counters the test moves.
#include <gtest/gtest.h>

#include <cstdint>

#include "runtime/module.hpp"
#include "runtime/spec.hpp"

namespace hibre::rt {
namespace {

int64_t g_wall = 0;
int64_t g_mono = 0;
int64_t wall() { return g_wall; }
int64_t mono() { return g_mono; }

struct Ticking {
  Bus bus{"memq://"};
  ModuleSpec spec{"ticking", "a task and nothing else"};
  Module module;
  Ticking() : module((spec.period(0.01), spec), bus, options()) {}
  static ModuleOptions options() {
    ModuleOptions o;
    o.wall_clock = wall;
    o.monotonic_clock = mono;
    return o;
  }
  // Advances both clocks by 10 ms (one period) and lets the module run.
  void advance(int n) {
    for (int i = 0; i < n; ++i) {
      g_wall += 10000;
      g_mono += 10000;
      module.spin_once(0);
    }
  }
};

TEST(WallClock, AStepBackOfTheWallClockDoesNotStallThePeriods) {
  g_wall = 1'800'000'000'000'000;
  g_mono = 5'000'000;
  Ticking t;
  t.advance(10);
  EXPECT_EQ(t.module.status().cycles, 10);
  g_wall -= 3600LL * 1000000;  // an hour back
  t.advance(10);
  EXPECT_EQ(t.module.status().cycles, 20);
  EXPECT_EQ(t.module.context().now_utime(), g_wall);  // the task's time is still the wall clock
}

TEST(WallClock, AStepForwardOfTheWallClockDoesNotBurstOrSkip) {
  g_wall = 1'800'000'000'000'000;
  g_mono = 5'000'000;
  Ticking t;
  t.advance(5);
  g_wall += 3600LL * 1000000;  // an hour ahead
  t.module.spin_once(0);       // no monotonic time passed: no period due
  EXPECT_EQ(t.module.status().cycles, 5);
  EXPECT_EQ(t.module.status().overruns, 0);
  t.advance(5);
  EXPECT_EQ(t.module.status().cycles, 10);
}

}  // namespace
}  // namespace hibre::rt
