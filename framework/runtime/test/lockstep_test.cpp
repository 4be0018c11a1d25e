// The lockstep clock and sim-mode modules on memq://, in one process.
#include <gtest/gtest.h>

#include <hibre/example_move_t.hpp>
#include <hibre/example_state_t.hpp>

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
  EXPECT_EQ(clock.now_utime(), 100000);
  EXPECT_EQ(ma.status().cycles, 10);  // every other tick
  EXPECT_EQ(mb.status().cycles, 10);
  EXPECT_EQ(mb.context().now_utime(), 100000);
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
  const auto* seen = upstream.latest();
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(seen->position, 7);
}

}  // namespace
}  // namespace hibre::rt
