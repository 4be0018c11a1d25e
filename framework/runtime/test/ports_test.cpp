// Typed handles (ports.hpp) on a module made here, run by the test rig:
// inputs taken once, posters with their header, outputs on their channel,
// parameters and the once-per-change on_parameters codel, typed state.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include <hibre/empty_t.hpp>
#include <hibre/example_state_t.hpp>
#include <hibre/text_t.hpp>

#include "runtime/logging.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::rt::testing {
namespace {

using State = hibre::example_state_t;

// What the probe's codels saw, for the test to check.
struct Seen {
  int configured = 0;     // on_parameters runs
  double gain = 0;        // the gain in force
  int64_t taken = 0;      // new inputs taken
  double last_position = 0;
};

struct Probe {
  std::shared_ptr<Seen> seen = std::make_shared<Seen>();
  ModuleSpec spec{"probe", "a module that uses each kind of handle"};
  Param<double> gain = spec.param<double>("gain", 1.0, "a factor", validators::in_range(0, 10));
  Param<std::string> label = spec.param<std::string>("label", "a", "a name");
  Input<State> in = spec.input<State>("in", "HIBRE/peer/state", "a peer's state");
  Poster<State> out = spec.poster<State>("out", "the input, scaled, when a new one came");
  Output<State> wire = spec.output<State>("wire", "PROBE/wire", "every period");

  Probe() {
    spec.period(0.01).state(seen);
    spec.on_parameters([this](Context& ctx) {
      ++ctx.state<Seen>().configured;
      ctx.state<Seen>().gain = gain.get();
    });
    spec.every_period([this](Context& ctx) {
      Seen& s = ctx.state<Seen>();
      State w{};
      w.position = ctx.now_s();
      wire.send(w);
      const State* m = in.take_new();
      if (!m) return;
      ++s.taken;
      s.last_position = m->position;
      State o{};
      o.position = s.gain * m->position;
      out.publish(o);
    });
  }
};

State at(double position) {
  State s{};
  s.position = position;
  return s;
}

TEST(Ports, AnInputIsTakenOnceAndTheOnesOverwrittenAreCounted) {
  Probe p;
  Rig rig(std::move(p.spec));
  auto out = rig.record_poster<State>("out");
  rig.periods(1);
  EXPECT_EQ(p.seen->taken, 0);
  EXPECT_EQ(p.in.latest(), nullptr);
  rig.feed("in", at(1));
  rig.periods(3);  // one new input: taken once, not every period
  EXPECT_EQ(p.seen->taken, 1);
  rig.feed("in", at(2));
  rig.feed("in", at(3));  // overwrites 2 before a period saw it
  rig.periods(1);
  EXPECT_EQ(p.seen->taken, 2);
  EXPECT_EQ(p.seen->last_position, 3);
  EXPECT_EQ(p.in.count(), 3);
  EXPECT_EQ(p.in.skipped(), 1);
  ASSERT_EQ(out->size(), 2u);
  // The poster's header: sequence from 1, the module's time and name.
  EXPECT_EQ((*out)[0].header.sequence, 1);
  EXPECT_EQ((*out)[1].header.sequence, 2);
  EXPECT_EQ((*out)[1].header.utime, rig.utime);
  EXPECT_EQ((*out)[1].header.source, "probe");
}

TEST(Ports, OnParametersRunsOncePerChangeNotEveryPeriod) {
  Probe p;
  Rig rig(std::move(p.spec));
  rig.periods(5);
  EXPECT_EQ(p.seen->configured, 1);  // before the first codel
  EXPECT_EQ(rig.set("gain", "2.5").status, Reply::Status::Done);
  EXPECT_EQ(p.seen->configured, 1);  // at the next codel, not in the reply path
  rig.feed("in", at(2));
  rig.periods(3);
  EXPECT_EQ(p.seen->configured, 2);
  EXPECT_EQ(p.seen->gain, 2.5);
  EXPECT_EQ(rig.set("gain", "2.5").status, Reply::Status::Done);  // the same value: no change
  EXPECT_EQ(rig.set("gain", "11").exception, exc::kInvalidArgument);
  rig.periods(2);
  EXPECT_EQ(p.seen->configured, 2);
  EXPECT_FALSE(p.label.set("b"));  // a handle sets it too
  rig.periods(1);
  EXPECT_EQ(p.seen->configured, 3);
  EXPECT_EQ(p.label.get(), "b");
}

TEST(Ports, AnOutputGoesToItsChannelAndCanBeRemapped) {
  Probe p;
  Rig rig(std::move(p.spec), ModuleOptions{"probe", ClockMode::Wall, {{"wire", "ELSEWHERE"}}});
  auto moved = rig.record<State>("ELSEWHERE");
  auto default_channel = rig.record<State>("PROBE/wire");
  rig.periods(2);
  ASSERT_EQ(moved->size(), 2u);
  EXPECT_TRUE(default_channel->empty());
  EXPECT_DOUBLE_EQ(moved->back().position, 0.02);
}

TEST(Ports, AMessageOfAnotherTypeOnAnInputIsCountedNotSeen) {
  Probe p;
  Rig rig(std::move(p.spec));
  hibre::text_t t{};
  t.text = "not a state";
  rig.feed("in", t);
  rig.periods(1);
  EXPECT_EQ(p.in.latest(), nullptr);
  EXPECT_EQ(rig.module.status().undecodable, 1);
}

TEST(PortsDeathTest, ADuplicateOrReservedNameFailsWhenTheSpecIsBuilt) {
  EXPECT_DEATH(
      {
        ModuleSpec s("dup", "");
        s.poster<State>("x", "");
        s.input<State>("x", "C", "");
      },
      "'x' declared twice");
  EXPECT_DEATH(
      {
        ModuleSpec s("reserved", "");
        s.poster<State>("status", "");
      },
      "reserved");
}

TEST(PortsDeathTest, TheStateIsCheckedAgainstItsDeclaredType) {
  ModuleSpec spec("typed", "");
  spec.state(std::make_shared<Seen>());
  spec.function<hibre::empty_t, hibre::empty_t>("Wrong", "", [](Context& ctx, const hibre::empty_t&,
                                                                hibre::empty_t&) {
    ctx.state<State>();  // not the declared Seen
    return Outcome::Ok();
  });
  Rig rig(std::move(spec));
  EXPECT_DEATH(rig.call("Wrong", hibre::empty_t{}), "not the type its spec declared");
}

TEST(Ports, TheStateIsReachedAsItsDeclaredTypeOnly) {
  ModuleSpec spec("typed", "");
  auto seen = std::make_shared<Seen>();
  spec.state(seen);
  EXPECT_EQ(spec.state_as<Seen>(), seen);
  EXPECT_EQ(spec.state_as<State>(), nullptr);
}

TEST(PortsDeathTest, ASpecRunsInOneModuleAtATime) {
  Probe p;
  Bus bus("memq://");
  Module first(p.spec, bus, ModuleOptions{});
  EXPECT_DEATH(Module second(p.spec, bus, ModuleOptions{}), "already runs in another Module");
}

TEST(PortsDeathTest, APosterUsedWithoutAModuleIsABug) {
  ModuleSpec spec("alone", "");
  Poster<State> p = spec.poster<State>("p", "");
  State s{};
  EXPECT_DEATH(p.publish(s), "outside a running Module");
}

TEST(Logging, UnknownLevelsAreRefusedAndTheLimiterHoldsBackBursts) {
  EXPECT_THROW(init_logging("t", "loud"), std::invalid_argument);
  init_logging("t", "warning");
  EXPECT_EQ(spdlog::default_logger()->level(), spdlog::level::warn);
  LogLimiter limit(2, std::chrono::hours(1));
  EXPECT_TRUE(limit.allow());
  EXPECT_TRUE(limit.allow());
  EXPECT_FALSE(limit.allow());
  EXPECT_FALSE(limit.allow());
}

}  // namespace
}  // namespace hibre::rt::testing
