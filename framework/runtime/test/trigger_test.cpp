// Triggers (ModuleSpec::trigger): on the wall clock a new message on a
// trigger input runs the task's step at once, not at its next period; the
// period still bounds the time between two steps; one step runs at a time; in
// lockstep a trigger changes nothing. The module runs on memq:// over the real
// Bus and Module; its clocks are two counters the test moves, so that "before
// its period" is exact and no test depends on the machine's timing.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <hibre/clock_tick_t.hpp>
#include <hibre/rate_t.hpp>

#include "runtime/module.hpp"
#include "runtime/spec.hpp"

namespace hibre::rt {
namespace {

int64_t g_mono = 0;
int64_t clock_now() { return g_mono; }

constexpr int64_t kPeriodUs = 100000;  // 100 ms: a trigger 5 ms in is far from it

// What the task saw at each step.
struct Seen {
  std::vector<double> hz;      // the new rate_t of each step (-1: none new)
  std::vector<double> step_s;  // ctx.step_s() of each step
  std::vector<int64_t> skipped;
  int depth = 0, max_depth = 0;
};

// A module with one input, "rate", a trigger or not; its task records what it sees.
struct Triggered {
  Bus bus{"memq://"};
  ModuleSpec spec{"trig", "a task and one input"};
  std::shared_ptr<Seen> seen = std::make_shared<Seen>();
  Input<hibre::rate_t> rate = spec.input<hibre::rate_t>("rate", "TEST/rate", "a rate");
  std::unique_ptr<Module> module;

  explicit Triggered(bool trigger, ClockMode clock = ClockMode::Wall, bool echo = false) {
    spec.period(kPeriodUs * 1e-6);
    if (trigger) spec.trigger(rate);
    spec.every_period([this, echo](Context& ctx) {
      Seen& s = *seen;
      s.max_depth = std::max(s.max_depth, ++s.depth);
      const hibre::rate_t* r = rate.take_new();
      s.hz.push_back(r ? r->hz : -1);
      s.step_s.push_back(ctx.step_s());
      s.skipped.push_back(rate.skipped());
      if (echo) {  // its own trigger, from inside the step
        hibre::rate_t again{};
        again.hz = r ? r->hz + 1 : 0;
        bus.publish("TEST/rate", again);
      }
      --s.depth;
    });
    g_mono = 1'000'000;
    ModuleOptions o;
    o.clock = clock;
    o.wall_clock = clock_now;
    o.monotonic_clock = clock_now;
    module = std::make_unique<Module>(spec, bus, o);
  }
  // The clocks move by us, then the module spins once (no wait).
  void spin_after(int64_t us) {
    g_mono += us;
    module->spin_once(0);
  }
  void send(double hz) {
    hibre::rate_t r{};
    r.hz = hz;
    bus.publish("TEST/rate", r);
  }
  int64_t cycles() { return module->status().cycles; }
};

TEST(Trigger, ANewMessageRunsTheStepBeforeItsPeriod) {
  Triggered t(true);
  t.spin_after(0);  // the first period
  ASSERT_EQ(t.cycles(), 1);
  t.send(7);
  t.spin_after(5000);  // 5 ms into a 100 ms period
  ASSERT_EQ(t.cycles(), 2);
  EXPECT_EQ(t.seen->hz.back(), 7);
  EXPECT_DOUBLE_EQ(t.seen->step_s.back(), 0.005);  // a limit counts on the time since the last step
  // Nothing new: no step until a period after the triggered one.
  t.spin_after(kPeriodUs - 1);
  EXPECT_EQ(t.cycles(), 2);
  t.spin_after(1);  // the period bounds the time between two steps (watchdogs)
  ASSERT_EQ(t.cycles(), 3);
  EXPECT_EQ(t.seen->hz.back(), -1);
  EXPECT_DOUBLE_EQ(t.seen->step_s.back(), kPeriodUs * 1e-6);
}

TEST(Trigger, WithoutATriggerTheMessageWaitsForThePeriod) {
  Triggered t(false);
  t.spin_after(0);
  t.send(7);
  t.spin_after(5000);
  EXPECT_EQ(t.cycles(), 1);  // received, not stepped
  t.spin_after(kPeriodUs - 5000);
  ASSERT_EQ(t.cycles(), 2);
  EXPECT_EQ(t.seen->hz.back(), 7);
}

TEST(Trigger, ABurstRunsOneStepWithTheLatest) {
  Triggered t(true);
  t.spin_after(0);
  t.send(1);
  t.send(2);
  t.send(3);
  t.spin_after(1000);  // one dispatch of the three, then one step
  ASSERT_EQ(t.cycles(), 2);
  EXPECT_EQ(t.seen->hz.back(), 3);
  EXPECT_EQ(t.seen->skipped.back(), 2);
}

TEST(Trigger, AStepNeverRunsInsideAnother) {
  Triggered t(true, ClockMode::Wall, /*echo=*/true);  // each step publishes on its own trigger
  for (int i = 0; i < 20; ++i) t.spin_after(100);
  EXPECT_EQ(t.seen->max_depth, 1);
  // One step per dispatch at most: the echo of step k triggers step k + 1.
  EXPECT_GE(t.cycles(), 10);
  EXPECT_LE(t.cycles(), 21);
  for (size_t k = 1; k < t.seen->hz.size(); ++k) EXPECT_EQ(t.seen->skipped[k], 0) << "step " << k;
}

TEST(Trigger, InLockstepTheStepRunsOnItsTicksOnly) {
  Triggered t(true, ClockMode::Sim);
  t.send(7);
  t.spin_after(1000);
  t.spin_after(kPeriodUs);
  EXPECT_EQ(t.cycles(), 0);  // a trigger does not step a lockstep module
  hibre::clock_tick_t tick{};
  tick.tick = 1;
  tick.utime = 0;
  tick.due = {"trig"};  // the tick names the members that step
  tick.n_due = 1;
  t.bus.publish(kTickChannel, tick);
  t.module->spin_once(0);
  ASSERT_EQ(t.cycles(), 1);
  EXPECT_EQ(t.seen->hz.back(), 7);
  EXPECT_DOUBLE_EQ(t.seen->step_s.back(), kPeriodUs * 1e-6);  // lockstep: always the period
}

TEST(Trigger, TheInterfaceSaysWhichInputsTrigger) {
  Triggered t(true);
  const auto j = t.spec.interface_json("trig");
  EXPECT_EQ(j["inputs"][0]["triggers"], true);
  Triggered u(false);
  EXPECT_EQ(u.spec.interface_json("trig")["inputs"][0]["triggers"], false);
}

TEST(TriggerDeathTest, AnInputOfAnotherSpecIsASpecBug) {
  ModuleSpec a("a", "one"), b("b", "two");
  const auto in = b.input<hibre::rate_t>("rate", "TEST/rate", "b's");
  EXPECT_DEATH(a.trigger(in), "not an input of this spec");
}

}  // namespace
}  // namespace hibre::rt
