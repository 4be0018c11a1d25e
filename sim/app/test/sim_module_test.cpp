// The simulator as a module, in one process on memq://: its declaration
// (parameters, the hardware's input and outputs), and its task run by the
// runtime's clock source, ticking a peer module in lockstep.
#include <gtest/gtest.h>

#include <functional>
#include <utility>

#include <hibre/empty_t.hpp>
#include <hibre/ground_truth_t.hpp>
#include <hibre/hw_motors_t.hpp>

#include "runtime/client.hpp"
#include "runtime/clock_source.hpp"
#include "runtime/module.hpp"
#include "app/sim_module.hpp"

namespace hibre::sim {
namespace {

const std::string kRoom = std::string(HIBRE_WORLDS_DIR) + "/empty_room.yaml";

TEST(SimModule, TheSeedIsAnUnsigned32BitNumber) {
  auto spec = make_sim_spec();
  auto& p = spec.params();
  const auto negative = p.set("seed", -1);
  ASSERT_TRUE(negative.has_value());
  EXPECT_NE(negative->find("seed"), std::string::npos) << *negative;
  EXPECT_TRUE(p.set("seed", 4294967296LL).has_value());
  EXPECT_FALSE(p.set("seed", 0).has_value());
  EXPECT_FALSE(p.set("seed", 4294967295LL).has_value());
  EXPECT_EQ(config_from_parameters(p).seed, 4294967295u);
}

TEST(SimModule, TheInterfaceDeclaresTheHardwareChannels) {
  const auto j = make_sim_spec().interface_json("sim");
  ASSERT_EQ(j["inputs"].size(), 1u);
  EXPECT_EQ(j["inputs"][0]["name"], "motors");
  EXPECT_EQ(j["inputs"][0]["channel"], "HIBRE_HW/motors");
  EXPECT_EQ(j["inputs"][0]["type"], "hibre.hw_motors_t");
  std::map<std::string, std::string> outputs;
  for (const auto& o : j["outputs"]) outputs[o["name"]] = o["channel"];
  const std::map<std::string, std::string> want{{"encoders", "HIBRE_HW/encoders"},
                                                {"laser", "HIBRE_HW/laser"},
                                                {"camera", "HIBRE_HW/camera"},
                                                {"truth", "HIBRE_SIM/truth"}};
  EXPECT_EQ(outputs, want);
}

TEST(SimModule, ThePeriodIsTheStep) {
  auto spec = make_sim_spec();
  ASSERT_FALSE(spec.params().set("dt", 0.01).has_value());
  prepare_simulator(spec, kRoom);
  EXPECT_EQ(spec.period_s(), 0.01);
}

TEST(SimModule, ABadWorldIsAnErrorBeforeAnythingRuns) {
  auto spec = make_sim_spec();
  EXPECT_THROW(prepare_simulator(spec, "/nonexistent/world.yaml"), std::runtime_error);
}

// A module that only counts its periods, in lockstep.
rt::ModuleSpec peer_spec() {
  rt::ModuleSpec s("peer", "counts its periods");
  s.period(0.01);
  return s;
}

struct LockstepRig {
  rt::Bus bus{"memq://"};
  rt::ModuleSpec sim = make_sim_spec();
  rt::ModuleSpec peer = peer_spec();
  rt::Module peer_module{peer, bus, rt::ModuleOptions{"peer", rt::ClockMode::Sim, {}}};
  std::vector<hibre::ground_truth_t> truth;

  LockstepRig() {
    EXPECT_FALSE(sim.params().set("camera_rate_hz", 0).has_value());
    prepare_simulator(sim, kRoom);
    bus.subscribe(kTruthChannel, [this](const rt::Message& m) {
      hibre::ground_truth_t t{};
      ASSERT_TRUE(rt::decode(m.data, m.size, t));
      truth.push_back(t);
    });
  }
  // first(): run once the sim's module exists (memq drops what is published
  // before a subscription), before the first step.
  rt::ClockSourceResult run(double seconds, std::function<void()> first = {}) {
    rt::ClockSourceOptions o;
    o.modules = {"peer"};
    o.end_utime = static_cast<int64_t>(seconds * 1e6);
    auto& st = *std::static_pointer_cast<SimState>(sim.state_object());
    o.done = [&st, first]() mutable {
      if (first) std::exchange(first, {})();
      return st.stop_requested;
    };
    return rt::run_clock_source(sim, bus, rt::ModuleOptions{"sim", rt::ClockMode::Sim, {}}, o);
  }
};

TEST(SimModule, TheClockSourceStepsTheWorldAndTicksThePeers) {
  LockstepRig rig;
  hibre::hw_motors_t cmd{};
  cmd.q_ri = cmd.q_le = 1.0;
  // Seen from the second step on: it is received while the first one waits for acks.
  const auto r = rig.run(0.1, [&] { rig.bus.publish(kMotorsChannel, cmd); });
  EXPECT_EQ(r.utime, 100000);
  EXPECT_EQ(r.why, "end time reached");
  rig.bus.handle(0);
  ASSERT_EQ(rig.truth.size(), 20u);  // one per 5 ms step
  EXPECT_EQ(rig.truth.back().utime, 100000);
  EXPECT_EQ(rig.peer_module.status().cycles, 10);  // its 10 ms period on 5 ms steps
  // Ticked only when due (5, 15, ..., 95 ms: its phase is set by the first
  // tick), the steps between run without a barrier.
  EXPECT_EQ(rig.peer_module.context().now_utime(), 95000);
  // The command drove the robot forward (+x) from the second step, up the
  // motors' ramp: 0.1 rad/s, then 0.05 more per step up to 1 rad/s (r = 0.1 m).
  EXPECT_EQ(rig.truth[0].v, 0.0);
  EXPECT_NEAR(rig.truth[1].v, 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(rig.truth.back().x - rig.truth[0].x, 0.1 * (19 * (0.1 + 1.0) / 2) * 0.005, 1e-12);
}

TEST(SimModule, TheStopServiceEndsTheRun) {
  LockstepRig rig;
  rt::Client client(rig.bus, "test");
  const auto r = rig.run(10.0, [&] { client.send("sim", "Stop", hibre::empty_t{}); });
  EXPECT_EQ(r.why, "stopped on request");
  EXPECT_EQ(r.utime, 5000);  // the request came during the first step's wait
  client.spin(0);
}

TEST(SimModule, OnTheWallClockTheSameStepsRunInRealTime) {
  LockstepRig rig;  // the peer is not ticked: nothing waits for it
  rt::ClockSourceOptions o;
  o.lockstep = false;
  o.end_utime = 20000;
  const auto r = rt::run_clock_source(rig.sim, rig.bus, rt::ModuleOptions{"sim", rt::ClockMode::Wall, {}}, o);
  rig.bus.handle(0);
  EXPECT_EQ(r.utime, 20000);
  ASSERT_EQ(rig.truth.size(), 4u);
  EXPECT_EQ(rig.truth.back().utime, 20000);
  EXPECT_EQ(rig.peer_module.status().cycles, 0);
}

}  // namespace
}  // namespace hibre::sim
