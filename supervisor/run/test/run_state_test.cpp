// RunState with made-up events: what a run is and what it does next.
#include "run/run_state.hpp"

#include <gtest/gtest.h>

#include "mission/mission_parser.hpp"

namespace hibre::supervisor {
namespace {

using Kind = RunState::ExitVerdict::Kind;
using launcher::ExitStatus;

const char* kMission = R"(world: empty_room
timeout_s: 60
modules:
  - {name: sim, binary: hibre-sim}
  - {name: base, binary: hibre-base}
tasks:
  - {name: a, module: base, service: SetVelocity, timeout_s: 6}
)";

TEST(RunState, AModuleRefusingItsParametersWhileStartingIsBadInput) {
  RunState s;
  s.started("base", 10);
  const auto v = s.exited("base", ExitStatus::exited(2), "; base.log ends with: bad speed");
  EXPECT_EQ(v.kind, Kind::startup_failed);
  EXPECT_TRUE(v.bad_input);
  EXPECT_EQ(v.message, "module 'base' exited with code 2 while starting; base.log ends with: bad speed");
  EXPECT_TRUE(s.down("base"));
  EXPECT_TRUE(s.fail_startup("module_failed", v.message, v.bad_input));
  EXPECT_EQ(s.phase(), RunState::Phase::stopping);
  EXPECT_EQ(s.exit_code(false), 2);
}

TEST(RunState, ACrashWhileStartingIsAFailureNotBadInput) {
  RunState s;
  const auto v = s.exited("sim", ExitStatus::killed(11), "");
  EXPECT_EQ(v.kind, Kind::startup_failed);
  EXPECT_FALSE(v.bad_input);
  s.fail_startup("module_failed", v.message, v.bad_input);
  EXPECT_EQ(s.exit_code(false), 1);
}

TEST(RunState, AnExitWhileRunningIsADeathAndARestartBringsItBack) {
  RunState s;
  s.started("base", 10);
  s.begin(1.0, 0.0);
  EXPECT_EQ(s.exited("base", ExitStatus::killed(9), "").kind, Kind::dead);
  EXPECT_TRUE(s.down("base"));
  s.restarted("base", 11);
  EXPECT_FALSE(s.down("base"));
  EXPECT_EQ(s.pids("base"), (std::vector<int>{10, 11}));
  s.stopping();
  EXPECT_EQ(s.exited("base", ExitStatus::exited(1), "").kind, Kind::nothing);
}

TEST(RunState, ARunEndsOnceAndTheFirstEndWins) {
  RunState s;
  s.begin(1.5, 0.25);
  EXPECT_TRUE(s.measuring());
  EXPECT_TRUE(s.end("reached", "all tasks done", 3.0, 10.25));
  EXPECT_FALSE(s.measuring());
  EXPECT_FALSE(s.end("supervisor_error", "late", 4.0, 11.0));
  EXPECT_FALSE(s.fail_startup("aborted", "late", true));
  EXPECT_EQ(s.outcome(), "reached");
  EXPECT_EQ(*s.wall_end(), 3.0);
  EXPECT_EQ(*s.sim_end() - *s.sim_start(), 10.0);
  EXPECT_EQ(s.exit_code(true), 0);
}

TEST(RunState, TheFirstCollisionAbortsOnceAndOnlyWhileMeasuring) {
  RunState s;
  Figures f;
  f.first_collision_utime = 2500000;
  f.first_collision_with = "walls[2]";
  EXPECT_FALSE(s.collision(f)) << "not measuring yet";
  s.begin(0, 0.0);
  const auto a = s.collision(f);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->outcome, "collision");
  EXPECT_EQ(a->reason, "the robot touched walls[2] at t = 2.500 s (simulator's truth)");
  EXPECT_FALSE(s.collision(f)) << "once";
}

TEST(RunState, AHungModuleIsKilledAndAGoneOneOnlyReported) {
  RunState s;
  s.begin(0, 0.0);
  const auto hung = s.silence({"servo", false, 0.5123}, true);
  EXPECT_EQ(hung.message, "servo published no status for 0.512 s: declared dead");
  EXPECT_TRUE(hung.kill);
  const auto gone = s.silence({"servo", false, 0.6}, false);
  EXPECT_FALSE(gone.kill);
  const auto never = s.silence({"tracker", true, 15.0}, true);
  EXPECT_EQ(never.message, "tracker did not publish its status within 15.0 s of its start");
  s.stopping();
  EXPECT_TRUE(s.silence({"servo", false, 3.0}, true).message.empty()) << "expected while stopping";
  EXPECT_FALSE(s.silence({"servo", false, 3.0}, true).kill);
}

TEST(RunState, TheRobotIsStoppedAndDisabledUnlessTheGoalWasReached) {
  const mission::Mission m = mission::parse_mission_text(kMission, "m.yaml");
  auto names = [](const std::vector<mission::Request>& rs) {
    std::string out;
    for (const auto& r : rs) out += (out.empty() ? "" : " ") + r.module + "." + r.service;
    return out;
  };
  EXPECT_EQ(names(RunState::stop_requests(m, "reached", true)), "base.Stop");
  EXPECT_EQ(names(RunState::stop_requests(m, "timeout", true)), "base.Stop base.Disable");
  EXPECT_EQ(names(RunState::stop_requests(m, "timeout", false)), "base.Stop");
  mission::Mission none = m;
  none.stop.reset();
  EXPECT_EQ(names(RunState::stop_requests(none, "collision", true)), "base.Disable");
}

TEST(RunState, TheMissionStartsWhenEveryModuleIsUpAndHasSeenTheNewestTick) {
  using V = std::vector<std::string>;
  auto r = RunState::readiness({"base", "sim"}, true, std::nullopt, {});
  EXPECT_FALSE(r.ready);
  EXPECT_EQ(r.note, "waiting for base, sim");
  r = RunState::readiness({}, true, std::nullopt, {});
  EXPECT_FALSE(r.ready) << "in lockstep, not before a tick";
  EXPECT_EQ(r.note, "waiting for the first tick");
  r = RunState::readiness({}, true, Tick{1, 0}, V{"servo"});
  EXPECT_FALSE(r.ready) << "servo has not acknowledged tick 1";
  EXPECT_TRUE(RunState::readiness({}, true, Tick{1, 0}, {}).ready);
  EXPECT_TRUE(RunState::readiness({}, false, std::nullopt, {}).ready) << "wall clock: no tick";
  EXPECT_FALSE(RunState::readiness({"base"}, false, std::nullopt, {}).ready);
}

TEST(RunState, EachTickIsActedOnAtItsSimulatedTimeAndAcknowledgedAgainWhenResent) {
  RunState s;
  EXPECT_FALSE(s.reack(true)) << "nothing acted on yet: nothing to acknowledge";
  EXPECT_DOUBLE_EQ(s.sequencer_time(true, 7.0), 0.0);
  EXPECT_FALSE(s.sim_time(true, std::nullopt));
  EXPECT_DOUBLE_EQ(s.act_on(Tick{3, 2500000}), 2.5);
  EXPECT_EQ(s.acted()->tick, 3);
  EXPECT_FALSE(s.reack(false)) << "the clock did not resend";
  EXPECT_EQ(s.reack(true), 3);
  EXPECT_DOUBLE_EQ(s.sequencer_time(true, 7.0), 2.5) << "simulated, not wall";
  EXPECT_DOUBLE_EQ(*s.sim_time(true, 9000000), 2.5) << "the tick, not the truth";
  EXPECT_DOUBLE_EQ(s.act_on(Tick{4, 2510000}), 2.51);
  EXPECT_EQ(s.reack(true), 4);
}

TEST(RunState, UnderTheWallClockTimeIsWallAndSimulatedTimeTheTruths) {
  RunState s;
  EXPECT_DOUBLE_EQ(s.sequencer_time(false, 7.0), 7.0);
  EXPECT_FALSE(s.sim_time(false, std::nullopt));
  EXPECT_DOUBLE_EQ(*s.sim_time(false, 1500000), 1.5);
}

TEST(RunState, TheSimEndsFirstWhileTheLockstepGoesOnThenEveryModule) {
  const std::vector<std::string> modules{"base", "servo", "sim"};
  const auto stages = RunState::shutdown_order(modules, "sim");
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].stop, std::vector<std::string>{"sim"});
  ASSERT_TRUE(stages[0].wait_s);
  EXPECT_GT(*stages[0].wait_s, 0.0);
  EXPECT_TRUE(stages[0].keep_lockstep) << "the others still acknowledge its ticks";
  EXPECT_EQ(stages[1].stop, modules);
  EXPECT_FALSE(stages[1].wait_s) << "waited for to the end";
  EXPECT_FALSE(stages[1].keep_lockstep);
  const auto no_sim = RunState::shutdown_order({"base"}, "sim");
  ASSERT_EQ(no_sim.size(), 1u);
  EXPECT_EQ(no_sim[0].stop, std::vector<std::string>{"base"});
}

}  // namespace
}  // namespace hibre::supervisor
