// Reading a valid mission: every field lands where it should, defaults apply.
#include <gtest/gtest.h>

#include "mission/mission_parser.hpp"
#include "mission_text.hpp"

namespace hibre::mission {
namespace {

using test::kValidMission;
using test::line_of;

TEST(MissionParser, ReadsEveryField) {
  const Mission m = parse_mission_text(kValidMission, "unit.yaml");
  EXPECT_EQ(m.name, "unit");
  EXPECT_EQ(m.description, "a mission for unit tests");
  EXPECT_EQ(m.world, "empty-room");
  EXPECT_EQ(m.world_where.line, line_of(kValidMission, "world:"));
  EXPECT_EQ(m.clock, ClockMode::wall);
  EXPECT_DOUBLE_EQ(m.timeout_s, 30);
  EXPECT_EQ(m.seed, 7);

  ASSERT_EQ(m.modules.size(), 3u);
  EXPECT_EQ(m.modules[0].name, "sim");
  EXPECT_EQ(m.modules[0].binary, "hibre-sim");
  EXPECT_EQ(m.modules[0].parameters, nlohmann::json::object());
  EXPECT_EQ(m.modules[0].restart.when, RestartSpec::When::never);
  const ModuleSpec& base = m.modules[1];
  EXPECT_EQ(base.binary, "/opt/hibre/bin/hibre-base");
  EXPECT_EQ(base.parameters,
            nlohmann::json::parse(R"({"max_v": 0.5, "mode": "fast", "limits": [1, 2]})"));
  EXPECT_EQ(base.restart.when, RestartSpec::When::on_failure);
  EXPECT_EQ(base.restart.max_restarts, 2);
  EXPECT_DOUBLE_EQ(base.restart.initial_delay_s, 0.25);
  EXPECT_DOUBLE_EQ(base.restart.max_delay_s, 4);
  EXPECT_DOUBLE_EQ(base.restart.factor, 3);
  EXPECT_EQ(base.where.line, line_of(kValidMission, "- name: base"));
  EXPECT_EQ(m.modules[2].restart.when, RestartSpec::When::always);
  EXPECT_EQ(m.modules[2].restart.max_restarts, RestartSpec{}.max_restarts);
  EXPECT_EQ(m.module("servo"), &m.modules[2]);
  EXPECT_EQ(m.module("tracker"), nullptr);

  ASSERT_EQ(m.tasks.size(), 3u);
  const TaskSpec& follow = m.tasks[0];
  EXPECT_EQ(follow.name, "follow-wall");
  EXPECT_EQ(follow.request.module, "servo");
  EXPECT_EQ(follow.request.service, "FollowWall");
  EXPECT_EQ(follow.request.args, nlohmann::json::parse(R"({"distance": 0.8})"));
  EXPECT_DOUBLE_EQ(follow.timeout_s, 20);
  const ExceptionPolicy lost = follow.on_exception.by_exception.at("features_lost");
  EXPECT_EQ(lost.action, ExceptionPolicy::Action::retry);
  EXPECT_EQ(lost.retries, 2);
  EXPECT_EQ(lost.then, ExceptionPolicy::Action::skip);
  ASSERT_TRUE(follow.on_exception.fallback);
  EXPECT_EQ(follow.on_exception.fallback->action, ExceptionPolicy::Action::skip);
  EXPECT_EQ(follow.where.line, line_of(kValidMission, "- name: follow-wall"));

  // Unnamed tasks are called module.service, numbered when repeated.
  EXPECT_EQ(m.tasks[1].name, "base.SetVelocity");
  EXPECT_EQ(m.tasks[2].name, "base.SetVelocity-2");
  EXPECT_EQ(m.tasks[1].request.args, nlohmann::json::parse(R"({"v": 0.1, "w": 0, "duration": 2})"));
  EXPECT_EQ(m.tasks[2].request.args, nlohmann::json::object()) << "no args: an empty object";
  EXPECT_DOUBLE_EQ(m.tasks[2].timeout_s, 3.5);

  ASSERT_TRUE(m.on_exception.fallback);
  EXPECT_EQ(m.on_exception.fallback->action, ExceptionPolicy::Action::abort);
  EXPECT_EQ(m.on_exception.by_exception.at("timeout").retries, 1);
  EXPECT_EQ(m.on_exception.by_exception.at("obstacle").action, ExceptionPolicy::Action::skip);

  ASSERT_TRUE(m.stop) << "a mission with a base stops it with base.Stop by default";
  EXPECT_EQ(m.stop->module, "base");
  EXPECT_EQ(m.stop->service, "Stop");

  EXPECT_EQ(m.success.outcome, "reached");
  EXPECT_EQ(m.success.max_collisions, 1);
  EXPECT_EQ(m.success.min_clearance_m, 0.1);
  EXPECT_EQ(m.success.max_sim_time_s, 25);
  EXPECT_FALSE(m.success.max_final_feature_error_px);
}

TEST(MissionParser, Defaults) {
  const Mission m = parse_mission_text(R"(world: w
timeout_s: 5
modules: [{name: sim, binary: hibre-sim}]
tasks: [{module: sim, service: Reset, timeout_s: 1}]
)",
                                       "dir/minimal.yaml");
  EXPECT_EQ(m.name, "minimal") << "the file's stem";
  EXPECT_EQ(m.clock, ClockMode::sim) << "lockstep by default";
  EXPECT_EQ(m.seed, 1);
  EXPECT_FALSE(m.stop) << "no base, no default stop";
  EXPECT_FALSE(m.on_exception.fallback);
  EXPECT_EQ(m.success.outcome, "reached");
  EXPECT_EQ(m.success.max_collisions, 0);
  EXPECT_EQ(m.tasks[0].name, "sim.Reset");
}

TEST(MissionParser, StopCanBeChangedOrDisabled) {
  const std::string text = test::replaced(
      kValidMission,
      "success:", "stop: {module: servo, service: Halt, args: {hard: true}}\nsuccess:");
  const Mission m = parse_mission_text(text, "u.yaml");
  ASSERT_TRUE(m.stop);
  EXPECT_EQ(m.stop->module, "servo");
  EXPECT_EQ(m.stop->service, "Halt");
  EXPECT_EQ(m.stop->args, nlohmann::json::parse(R"({"hard": true})"));
  const Mission none = parse_mission_text(
      test::replaced(kValidMission, "success:", "stop: none\nsuccess:"), "u.yaml");
  EXPECT_FALSE(none.stop);
}

TEST(MissionParser, WrittenNamesWinOverGeneratedOnes) {
  const Mission m = parse_mission_text(R"(world: w
timeout_s: 5
modules: [{name: base, binary: b}]
tasks:
  - {module: base, service: Go, timeout_s: 1}
  - {name: base.Go-2, module: base, service: Stop, timeout_s: 1}
  - {module: base, service: Go, timeout_s: 1}
)",
                                       "n.yaml");
  EXPECT_EQ(m.tasks[0].name, "base.Go");
  EXPECT_EQ(m.tasks[1].name, "base.Go-2");
  EXPECT_EQ(m.tasks[2].name, "base.Go-3");
}

}  // namespace
}  // namespace hibre::mission
