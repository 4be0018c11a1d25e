// summary.json from a run's figures and records, with the mission's success
// criteria deciding `success`.
#include "run/summary.hpp"
#include "safe_text/safe_text.hpp"

#include <gtest/gtest.h>

#include "mission/mission_parser.hpp"

namespace hibre::supervisor {
namespace {

const char* kMission = R"(world: empty_room
timeout_s: 60
modules:
  - {name: sim, binary: hibre-sim}
  - {name: base, binary: hibre-base}
tasks:
  - {name: a, module: base, service: SetVelocity, timeout_s: 6}
  - {name: b, module: base, service: SetVelocity, timeout_s: 6}
success:
  max_collisions: 0
  min_clearance_m: 0.2
  max_final_distance_from_start_m: 0.3
)";

struct Fixture {
  mission::Mission mission = mission::parse_mission_text(kMission, "square.yaml");
  std::vector<mission::TaskRecord> records;
  TaskClock clock;
  SummaryInput in;

  Fixture() {
    records.resize(2);
    records[0].name = "a";
    records[0].outcome = "done";
    records[0].attempts = 1;
    records[1].name = "b";
    records[1].outcome = "done";
    records[1].attempts = 2;
    records[1].exception = "timeout";
    records[1].message = "no reply";
    // Sequencer times in wall seconds; the clock notes simulated ones.
    records[0].start_s = 0.1;
    clock.observe(records, 0.005);
    records[0].end_s = 0.3;
    records[1].start_s = 0.3;
    clock.observe(records, 4.255);
    records[1].end_s = 0.5;
    clock.observe(records, 7.5);
    in.mission = &mission;
    in.clock = "sim";
    in.seed = 3;
    in.world_file = "/w/empty_room.yaml";
    in.outcome = "reached";
    in.message = "all 2 tasks ended";
    in.tasks = &records;
    in.task_clock = &clock;
    in.has_truth = true;
    in.figures.path_length_m = 2.0;
    in.figures.min_clearance_m = 0.9;
    in.figures.final_distance_from_start_m = 0.1;
    in.figures.features_out_of_view_frames = 12;
    in.figures.camera_frames = 75;
    in.sim_time_s = 7.495;
    in.wall_time_s = 0.5;
    in.log_file = "run.lcmlog";
    in.log_events = 1234;
    in.log_channels = {{"HIBRE/base/status", 75}};
    ModuleReport base;
    base.name = "base";
    base.pids = {10, 12};
    base.restarts = 1;
    base.state = "stopped";
    base.last_exit = "exited with code 0";
    base.log = "base.log";
    in.modules = {base};
  }
};

TEST(Summary, ASuccessfulRun) {
  Fixture f;
  const nlohmann::json s = make_summary(f.in);
  EXPECT_EQ(s["success"], true);
  EXPECT_EQ(s["outcome"], "reached");
  EXPECT_TRUE(s["failed_criteria"].empty());
  EXPECT_EQ(s["mission"], "square");
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 7.495);
  EXPECT_DOUBLE_EQ(s["wall_time_s"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(s["real_time_factor"].get<double>(), 14.99);
  EXPECT_DOUBLE_EQ(s["path_length_m"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(s["min_clearance_m"].get<double>(), 0.9);
  EXPECT_EQ(s["collisions"], 0);
  // The world has a target (12 frames with a dot out of view), but this
  // mission looks for none: the figures about it do not apply.
  EXPECT_TRUE(s["features_out_of_view_frames"].is_null()) << "no target in this mission";
  EXPECT_TRUE(s["final_feature_error_px"].is_null()) << "no desired points in this mission";
  ASSERT_EQ(s["tasks"].size(), 2u);
  EXPECT_EQ(s["tasks"][0]["name"], "a");
  EXPECT_EQ(s["tasks"][0]["outcome"], "done");
  EXPECT_DOUBLE_EQ(s["tasks"][0]["sim_time_s"].get<double>(), 4.25) << "simulated, not wall";
  EXPECT_DOUBLE_EQ(s["tasks"][1]["sim_time_s"].get<double>(), 3.245);
  EXPECT_EQ(s["tasks"][1]["attempts"], 2);
  EXPECT_EQ(s["tasks"][1]["exception"], "timeout");
  EXPECT_FALSE(s["tasks"][0].contains("exception"));
  EXPECT_EQ(s["modules"][0]["pids"], nlohmann::json({10, 12}));
  EXPECT_EQ(s["modules"][0]["restarts"], 1);
  EXPECT_EQ(s["log"]["events"], 1234);
  EXPECT_EQ(s["log"]["channels"]["HIBRE/base/status"], 75);
  EXPECT_EQ(s["seed"], 3);
  EXPECT_EQ(s["clock"], "sim");
}

// The Fixture's mission with a servo task: a target and its desired points.
void give_a_target(Fixture& f) {
  mission::TaskSpec t = f.mission.tasks[0];
  t.name = "goto";
  t.request.args["s_star_px"] = {{100, 100}, {200, 100}, {200, 200}, {100, 200}};
  f.mission.tasks.push_back(t);
}

TEST(Summary, TheTargetsFiguresApplyOnlyToAMissionWithATarget) {
  Fixture f;
  f.in.figures.final_feature_error_px = 1.5;
  f.mission.success.max_features_out_of_view_frames = 20;
  nlohmann::json s = make_summary(f.in);
  EXPECT_TRUE(s["features_out_of_view_frames"].is_null());
  EXPECT_TRUE(s["final_feature_error_px"].is_null());
  EXPECT_EQ(s["success"], false) << "a criterion on a figure that does not apply is not met";
  EXPECT_EQ(s["failed_criteria"][0], "features_out_of_view_frames: not measured");
  give_a_target(f);
  s = make_summary(f.in);
  EXPECT_EQ(s["features_out_of_view_frames"], 12);
  EXPECT_DOUBLE_EQ(s["final_feature_error_px"].get<double>(), 1.5);
  EXPECT_EQ(s["success"], true) << s["failed_criteria"];
  f.in.has_truth = false;  // a target, but nothing measured
  s = make_summary(f.in);
  EXPECT_TRUE(s["features_out_of_view_frames"].is_null());
  EXPECT_TRUE(s["final_feature_error_px"].is_null());
}

TEST(Summary, TheFinalFeatureErrorMeetsItsCriterion) {
  Fixture f;
  give_a_target(f);
  f.mission.success.max_final_feature_error_px = 2.0;
  f.in.figures.final_feature_error_px = 1.5;
  nlohmann::json s = make_summary(f.in);
  EXPECT_DOUBLE_EQ(s["final_feature_error_px"].get<double>(), 1.5);
  EXPECT_EQ(s["success"], true);
  f.in.figures.final_feature_error_px = 2.5;
  s = make_summary(f.in);
  EXPECT_EQ(s["success"], false);
  ASSERT_EQ(s["failed_criteria"].size(), 1u);
  EXPECT_NE(s["failed_criteria"][0].get<std::string>().find("final_feature_error_px"),
            std::string::npos);
}

TEST(Summary, EveryFailedCriterionIsListed) {
  Fixture f;
  f.in.outcome = "collision";
  f.in.figures.collisions = 1;
  f.in.figures.min_clearance_m = 0.0;
  f.in.figures.first_collision_utime = 2500000;
  f.in.figures.first_collision_with = "pillar";
  const nlohmann::json s = make_summary(f.in);
  EXPECT_EQ(s["success"], false);
  EXPECT_EQ(s["outcome"], "collision");
  EXPECT_EQ(s["failed_criteria"].size(), 3u) << s["failed_criteria"].dump();
  EXPECT_EQ(s["first_collision"]["with"], "pillar");
  EXPECT_DOUBLE_EQ(s["first_collision"]["sim_time_s"].get<double>(), 2.5);
}

TEST(Summary, WithoutTruthTheFiguresAreNullAndCriteriaOnThemFail) {
  Fixture f;
  f.in.has_truth = false;
  f.in.sim_time_s.reset();
  const nlohmann::json s = make_summary(f.in);
  for (const char* k : {"path_length_m", "min_clearance_m", "collisions",
                        "features_out_of_view_frames", "final_distance_from_start_m",
                        "real_time_factor", "sim_time_s"})
    EXPECT_TRUE(s[k].is_null()) << k;
  EXPECT_EQ(s["success"], false) << "a criterion on a figure not measured fails";
  const mission::RunFigures r = run_figures(f.in);
  EXPECT_FALSE(r.min_clearance_m);
  EXPECT_FALSE(r.final_distance_from_start_m);
}

TEST(TaskClock, ATaskNotEndedHasNoDuration) {
  TaskClock c;
  std::vector<mission::TaskRecord> r(2);
  r[0].start_s = 1;
  c.observe(r, std::nullopt);  // no simulated time known yet: nothing noted
  c.observe(r, 10.0);
  EXPECT_FALSE(c.duration(0));
  r[0].end_s = 2;
  c.observe(r, 12.5);
  c.observe(r, 13.0);  // later observations do not move the marks
  EXPECT_DOUBLE_EQ(*c.duration(0), 2.5);
  EXPECT_FALSE(c.duration(1));
  EXPECT_FALSE(c.duration(7));
}

TEST(Summary, ALogThatCouldNotBeWrittenWholeIsNoSuccess) {
  Fixture f;
  f.in.log_error = "writing it failed (No space left on device)";
  f.in.log_lost = 60000;
  const nlohmann::json s = make_summary(f.in);
  EXPECT_EQ(s["success"], false);
  EXPECT_EQ(s["outcome"], "reached") << "what the mission did is still said";
  ASSERT_EQ(s["failed_criteria"].size(), 1u);
  EXPECT_NE(s["failed_criteria"][0].get<std::string>().find("the log is incomplete"),
            std::string::npos);
  EXPECT_EQ(s["log"]["complete"], false);
  EXPECT_EQ(s["log"]["lost"], 60000);
  EXPECT_EQ(make_summary(Fixture().in)["log"]["complete"], true);
}

TEST(Summary, AWorldWithoutObstaclesHasNoClearanceAndMeetsAClearanceCriterion) {
  Fixture f;
  f.in.figures.min_clearance_m.reset();  // FigureMeter: only the sim's 1e9 came
  const nlohmann::json s = make_summary(f.in);
  EXPECT_TRUE(s["min_clearance_m"].is_null());
  EXPECT_EQ(s["success"], true) << s["failed_criteria"];
}

TEST(Summary, TextThatIsNotUtf8IsWrittenWithReplacementCharacters) {
  Fixture f;
  f.in.message = "sim.log ends with: \xff\xfe\x01garbage";
  f.in.world_file = "/w/\xc3(.yaml";
  const std::string text = safe_text::dump_json(make_summary(f.in), 2);
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_EQ(back["message"], "sim.log ends with: \xEF\xBF\xBD\xEF\xBF\xBD\x01garbage");
  EXPECT_EQ(back["world"], "/w/\xEF\xBF\xBD(.yaml");
}

}  // namespace
}  // namespace hibre::supervisor

namespace hibre::supervisor {
namespace {

// Issue 13: what a log costs per simulated second, what the filter left
// out, and each module's peak resident size (only once a process ended).
TEST(Summary, LogBytesPerSimulatedSecondFilterAndPeakMemory) {
  Fixture f;
  f.in.log_bytes = 1499000;  // over 7.495 simulated seconds
  f.in.log_filter = {{"exclude", {"HIBRE/.*/status"}}, {"dropped", {{"HIBRE/base/status", 3}}}};
  f.in.modules[0].peak_rss_kb = 8192;
  f.in.modules[0].cpu_user_s = 1.25;
  f.in.modules[0].cpu_sys_s = 0.5;
  ModuleReport sim;
  sim.name = "sim";  // still running: no peak size yet
  f.in.modules.push_back(sim);
  const nlohmann::json s = make_summary(f.in);
  EXPECT_EQ(s["log"]["bytes"], 1499000);
  EXPECT_DOUBLE_EQ(s["log"]["bytes_per_sim_s"].get<double>(), 200000.0);
  EXPECT_EQ(s["log"]["filter"]["dropped"]["HIBRE/base/status"], 3);
  EXPECT_DOUBLE_EQ(s["modules"][0]["peak_rss_mb"].get<double>(), 8.0);
  EXPECT_DOUBLE_EQ(s["modules"][0]["cpu_user_s"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(s["modules"][0]["cpu_sys_s"].get<double>(), 0.5);
  EXPECT_FALSE(s["modules"][1].contains("peak_rss_mb"));
  EXPECT_FALSE(s["modules"][1].contains("cpu_user_s"));
  f.in.log_filter = nullptr;
  f.in.sim_time_s.reset();
  const nlohmann::json unfiltered = make_summary(f.in);
  EXPECT_FALSE(unfiltered["log"].contains("filter"));
  EXPECT_FALSE(unfiltered["log"].contains("bytes_per_sim_s"));  // no simulated time: no rate
}

}  // namespace
}  // namespace hibre::supervisor
