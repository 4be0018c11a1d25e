// The lockstep clock and sim-mode modules on memq://, in one process.
#include <gtest/gtest.h>

#include <hibre/empty_t.hpp>
#include <hibre/example_move_t.hpp>
#include <hibre/example_state_t.hpp>
#include <hibre/clock_tick_t.hpp>
#include <hibre/tick_ack_t.hpp>

#include <map>
#include <set>

#include "runtime/client.hpp"
#include "example/example.hpp"
#include "runtime/lockstep.hpp"
#include "runtime/module.hpp"

namespace hibre::rt {
namespace {

TEST(Lockstep, ModulesRunTheirTaskOnTicksAtTheirPeriod) {
  Bus bus("memq://");
  auto spec_a = example::make_spec();
  auto spec_b = example::make_spec();
  ModuleOptions a{"a", ClockMode::Sim, {}};
  ModuleOptions b{"b", ClockMode::Sim, {{"upstream", "HIBRE/a/state"}}};
  Module ma(spec_a, bus, a);
  Module mb(spec_b, bus, b);
  LockstepOptions lo;
  lo.dt_us = 5000;  // half the modules' 10 ms period
  LockstepClock clock(bus, {"a", "b"}, lo);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(clock.step().empty());
  // The last tick named nobody (no period due): the clock did not wait for
  // it to be handled.
  bus.handle(0);
  EXPECT_EQ(clock.now_utime(), 100000);
  EXPECT_EQ(ma.status().cycles, 10);  // every other tick
  EXPECT_EQ(mb.status().cycles, 10);
  EXPECT_EQ(mb.context().now_utime(), 100000);
}

// A clock source stepping at 5 ms ticks only when a member needs it: the
// members' task periods (10 ms), or the step after a reply.
TEST(Lockstep, TicksOnlyWhenAMemberIsDueOrHasReplied) {
  Bus bus("memq://");
  auto spec = example::make_spec();
  Module m(spec, bus, ModuleOptions{"a", ClockMode::Sim, {}});
  LockstepOptions lo;
  lo.dt_us = 5000;
  LockstepClock clock(bus, {"a"}, lo);
  std::vector<int64_t> ticked;
  for (int64_t t = 5000; t <= 100000; t += 5000) {
    if (!clock.needed_at(t)) continue;
    EXPECT_TRUE(clock.step_to(t).empty());
    ticked.push_back(t);
  }
  // The first tick (5 ms) sets the module's phase: 5, 15, 25, ... ms.
  ASSERT_EQ(ticked.size(), 10u);
  for (size_t i = 0; i < ticked.size(); ++i) EXPECT_EQ(ticked[i], 5000 + 10000 * static_cast<int64_t>(i));
  EXPECT_EQ(m.status().cycles, 10);

  // Between ticks nothing is needed before the module's next period (105 ms).
  EXPECT_FALSE(clock.needed_at(100000));
  // A reply (GetState answers at once, between two ticks) makes the module's
  // next acknowledgement ask for the very next step.
  Client client(bus, "t");
  const int64_t id = client.send("a", "GetState", hibre::empty_t{});
  for (int i = 0; i < 10 && !client.latest(id); ++i) client.spin(0);
  ASSERT_TRUE(client.latest(id));
  EXPECT_TRUE(clock.step_to(105000).empty());
  EXPECT_TRUE(clock.needed_at(110000)) << "the step after an acknowledgement that follows a reply";
  EXPECT_TRUE(clock.step_to(110000).empty());
  EXPECT_FALSE(clock.needed_at(112500));
  EXPECT_TRUE(clock.needed_at(115000));
}

// Only the members due at a tick step and acknowledge it: a 20 ms member
// under 10 ms ticks acknowledges every other one, and is not waited for in
// between; the tick names who is due.
TEST(Lockstep, OnlyTheMembersDueAtATickAcknowledgeIt) {
  Bus bus("memq://");
  auto spec_a = example::make_spec();
  auto spec_b = example::make_spec();
  spec_b.period(0.02);
  Module ma(spec_a, bus, ModuleOptions{"a", ClockMode::Sim, {}});
  Module mb(spec_b, bus, ModuleOptions{"b", ClockMode::Sim, {}});
  std::map<int64_t, std::set<std::string>> acks, named;
  bus.subscribe(kAckChannel, [&](const Message& m) {
    hibre::tick_ack_t a{};
    if (decode(m.data, m.size, a)) acks[a.tick].insert(a.module);
  });
  bus.subscribe(kTickChannel, [&](const Message& m) {
    hibre::clock_tick_t t{};
    if (decode(m.data, m.size, t)) named[t.tick] = std::set<std::string>(t.due.begin(), t.due.end());
  });
  LockstepOptions lo;
  lo.dt_us = 10000;
  LockstepClock clock(bus, {"a", "b"}, lo);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(clock.step().empty());
  bus.handle(0);
  EXPECT_EQ(ma.status().cycles, 20);
  EXPECT_EQ(mb.status().cycles, 10);
  EXPECT_EQ(mb.context().now_utime(), 200000) << "time goes on at the ticks it is not due at";
  using Names = std::set<std::string>;
  EXPECT_EQ(named[1], (Names{"a", "b"})) << "no acknowledgement yet: every member";
  EXPECT_EQ(named[2], Names{"a"});
  EXPECT_EQ(acks[2], Names{"a"});
  EXPECT_EQ(named[3], (Names{"a", "b"}));
  EXPECT_EQ(acks[3], (Names{"a", "b"}));
  EXPECT_EQ(acks[20], Names{"a"});
  // A reply makes the next tick one for all: the member that got a request
  // between two ticks can say so in its acknowledgement.
  Client client(bus, "t");
  const int64_t id = client.send("b", "GetState", hibre::empty_t{});
  for (int i = 0; i < 10 && !client.latest(id); ++i) client.spin(0);
  ASSERT_TRUE(client.latest(id));
  EXPECT_TRUE(clock.step().empty());  // 210 ms: b is due (its period)
  EXPECT_TRUE(clock.step().empty());  // 220 ms: b asked for the step after 210 ms: all
  bus.handle(0);
  EXPECT_EQ(named[22], (Names{"a", "b"}));
  EXPECT_EQ(acks[22], (Names{"a", "b"}));
  EXPECT_TRUE(clock.step().empty());
  bus.handle(0);
  EXPECT_EQ(named[23], (Names{"a", "b"})) << "b's period";
  EXPECT_TRUE(clock.step().empty());
  bus.handle(0);
  EXPECT_EQ(named[24], Names{"a"});
}

TEST(Lockstep, AModuleThatStopsAcknowledgingIsDeclaredDead) {
  Bus bus("memq://");
  auto spec = example::make_spec();
  Module m(spec, bus, ModuleOptions{"alive", ClockMode::Sim, {}});
  LockstepOptions lo;
  lo.ack_timeout_s = 0.1;
  lo.startup_timeout_s = 0.2;
  LockstepClock clock(bus, {"alive", "ghost"}, lo);
  auto dead = clock.step();
  ASSERT_EQ(dead.size(), 1u);
  EXPECT_EQ(dead[0], "ghost");
  EXPECT_TRUE(clock.step().empty());
  EXPECT_EQ(clock.live().size(), 1u);
}

TEST(Lockstep, AMemberDeclaredDeadThatAcknowledgesAgainIsWaitedForAgain) {
  // A loaded machine can stall a process past the ack timeout; when it
  // acknowledges again it must not be left out (the run would go on
  // without it, free-running).
  Bus bus("memq://");
  auto spec = example::make_spec();
  Module m(spec, bus, ModuleOptions{"alive", ClockMode::Sim, {}});
  LockstepOptions lo;
  lo.ack_timeout_s = 0.1;
  lo.startup_timeout_s = 0.2;
  LockstepClock clock(bus, {"alive", "stalled"}, lo);
  bool awake = false;
  clock.on_wait([&] {
    if (!awake) return;
    hibre::tick_ack_t ack{};
    ack.tick = clock.tick();
    ack.module = "stalled";
    ack.next_utime = 0;
    bus.publish(kAckChannel, ack);
  });
  ASSERT_EQ(clock.step(), std::vector<std::string>{"stalled"});
  EXPECT_TRUE(clock.take_readmitted().empty());
  // It wakes: first its answer to the tick it slept through, then it
  // answers the ticks it is sent.
  hibre::tick_ack_t late{};
  late.tick = clock.tick();
  late.module = "stalled";
  bus.publish(kAckChannel, late);
  awake = true;
  EXPECT_TRUE(clock.step().empty());
  EXPECT_EQ(clock.take_readmitted(), std::vector<std::string>{"stalled"});
  EXPECT_EQ(clock.live().count("stalled"), 1u);
  awake = false;
  // Live again: the next tick waits for it (and, silent, it is dead again).
  EXPECT_EQ(clock.step(), std::vector<std::string>{"stalled"});
}

TEST(Lockstep, AnActivityTakesTheSameSimulatedTimeWhateverTheWallClock) {
  Bus bus("memq://");
  auto spec = example::make_spec();
  Module m(spec, bus, ModuleOptions{"example", ClockMode::Sim, {}});
  LockstepClock clock(bus, {"example"});
  Client client(bus, "t");
  hibre::example_move_t mv{};
  mv.target = 0.5;
  mv.speed = 1.0;
  const int64_t id = client.send("example", "MoveTo", mv);
  int steps = 0;
  while (!(client.latest(id) && client.latest(id)->final()) && steps < 1000) {
    clock.step();
    client.spin(0);
    ++steps;
  }
  ASSERT_EQ(client.latest(id)->status, Reply::Status::Done);
  // 0.5 m at 1 m/s = 50 periods of 10 ms, +-1 for the tick of acceptance.
  EXPECT_NEAR(steps, 50, 1);
}

}  // namespace
}  // namespace hibre::rt

namespace hibre::rt {
namespace {

TEST(Lockstep, AnInputStampedAtTheCurrentTickIsSeenOnlyAtTheNext) {
  Bus bus("memq://");
  ModuleSpec spec("b", "reads an input");
  const Input<hibre::example_state_t> upstream =
      spec.input<hibre::example_state_t>("upstream", "HIBRE/upstream/state", "a peer's state");
  Module m(spec, bus, ModuleOptions{"b", ClockMode::Sim, {{"upstream", "HIBRE/a/state"}}});
  LockstepOptions lo;
  lo.dt_us = 10000;
  LockstepClock clock(bus, {"b"}, lo);
  clock.step();  // t = 10 ms
  hibre::example_state_t up{};
  up.header.utime = 10000;  // a peer's output of this very tick
  up.position = 7;
  bus.publish("HIBRE/a/state", up);
  bus.handle(0);
  EXPECT_EQ(upstream.latest(), nullptr);
  clock.step();  // t = 20 ms: now it is in the past
  bus.handle(0);  // b is not due (its period is 50 ms): the clock did not wait for it
  const auto* seen = upstream.latest();
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(seen->position, 7);
}

}  // namespace
}  // namespace hibre::rt
