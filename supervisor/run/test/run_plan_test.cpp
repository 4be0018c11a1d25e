// The run plan: command lines, output files, restart policies, the lockstep
// members and the seed, from a mission and the run's settings; and the
// refusals that must come before anything starts.
#include "run/run_plan.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mission/mission_parser.hpp"

namespace hibre::supervisor {
namespace {

namespace fs = std::filesystem;
using mission::MissionError;

// A temporary folder with fake executables (an empty script each).
class FakeBin {
 public:
  FakeBin() {
    char tmpl[] = "/tmp/hibre-run-plan-XXXXXX";
    dir_ = ::mkdtemp(tmpl);
    fs::create_directories(dir_ / "bin");
    fs::create_directories(dir_ / "path");
  }
  ~FakeBin() { fs::remove_all(dir_); }
  std::string add(const std::string& rel, bool executable = true) {
    const fs::path p = dir_ / rel;
    std::ofstream(p) << "#!/bin/sh\n";
    ::chmod(p.c_str(), executable ? 0755 : 0644);
    return p.string();
  }
  std::string dir(const std::string& rel = "") const { return (dir_ / rel).string(); }

 private:
  fs::path dir_;
};

const char* kMission = R"(world: empty_room
timeout_s: 60
seed: 5
modules:
  - name: sim
    binary: hibre-sim
    parameters: {dt: 0.01}
  - name: base
    binary: hibre-base
    parameters: {max_v: 0.5, robot: hibre2bis}
  - name: sick
    binary: hibre-sick
    restart: {when: on_failure, max_restarts: 2, initial_delay_s: 0.25, max_delay_s: 4, factor: 3}
tasks:
  - {module: base, service: Stop, timeout_s: 1}
)";

class RunPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* b : {"bin/hibre-sim", "bin/hibre-base", "bin/hibre-sick"}) bin_.add(b);
    settings_.world_file = "/worlds/empty_room.yaml";
    settings_.out_dir = "/runs/r1";
    settings_.bin_dir = bin_.dir("bin");
    settings_.path_env = bin_.dir("path");
  }
  mission::Mission parse(const std::string& text) {
    return mission::parse_mission_text(text, bin_.dir("m.yaml"));
  }
  FakeBin bin_;
  RunSettings settings_;
};

TEST_F(RunPlanTest, CommandLinesOfTheModulesAndOfTheSimInLockstep) {
  const RunPlan plan = plan_run(parse(kMission), settings_);
  ASSERT_EQ(plan.modules.size(), 3u);
  EXPECT_TRUE(plan.lockstep);
  // The modules in the mission's order, the sim last.
  EXPECT_EQ(plan.modules[0].name, "base");
  EXPECT_EQ(plan.modules[1].name, "sick");
  EXPECT_EQ(plan.modules[2].name, "sim");

  const ModuleLaunch& base = plan.modules[0];
  EXPECT_FALSE(base.is_sim);
  EXPECT_TRUE(base.lockstep);
  EXPECT_EQ(base.process.name, "base");
  const std::vector<std::string> base_argv{bin_.dir("bin/hibre-base"), "--name", "base",
                                           "--clock", "sim", "--params",
                                           R"({"max_v":0.5,"robot":"hibre2bis"})"};
  EXPECT_EQ(base.process.argv, base_argv);
  EXPECT_EQ(base.process.output_path, "/runs/r1/base.log");
  EXPECT_EQ(base.process.env.at("HIBRE_RUN_DIR"), "/runs/r1");
  EXPECT_EQ(base.process.restart.when, launcher::RestartPolicy::When::never);

  // No parameters: no --params at all.
  EXPECT_EQ(plan.modules[1].process.argv,
            (std::vector<std::string>{bin_.dir("bin/hibre-sick"), "--name", "sick", "--clock", "sim"}));

  const ModuleLaunch& sim = plan.modules[2];
  EXPECT_TRUE(sim.is_sim);
  EXPECT_FALSE(sim.lockstep);
  const std::vector<std::string> sim_argv{bin_.dir("bin/hibre-sim"), "--world", "/worlds/empty_room.yaml",
                                          "--clock", "sim", "--modules", "base,sick,supervisor",
                                          "--params", R"({"dt":0.01,"seed":5})"};
  EXPECT_EQ(sim.process.argv, sim_argv);
  EXPECT_EQ(sim.process.output_path, "/runs/r1/sim.log");
  EXPECT_GT(sim.process.stop_grace, std::chrono::milliseconds(2000))
      << "the sim may wait a lockstep timeout (2 s) before it sees SIGTERM";
  EXPECT_EQ(plan.lockstep_members, (std::vector<std::string>{"base", "sick", "supervisor"}));
  EXPECT_EQ(plan.seed, 5);
  EXPECT_EQ(plan.find("sick"), &plan.modules[1]);
  EXPECT_EQ(plan.find("servo"), nullptr);
}

TEST_F(RunPlanTest, RestartPoliciesMapOntoTheLaunchers) {
  const RunPlan plan = plan_run(parse(kMission), settings_);
  const launcher::RestartPolicy& r = plan.find("sick")->process.restart;
  EXPECT_EQ(r.when, launcher::RestartPolicy::When::on_failure);
  EXPECT_EQ(r.max_restarts, 2);
  EXPECT_EQ(r.initial_delay, std::chrono::milliseconds(250));
  EXPECT_EQ(r.max_delay, std::chrono::milliseconds(4000));
  EXPECT_EQ(r.factor, 3.0);
  EXPECT_NO_THROW(r.validate());
  mission::RestartSpec always;
  always.when = mission::RestartSpec::When::always;
  EXPECT_EQ(to_launcher_policy(always).when, launcher::RestartPolicy::When::always);
  EXPECT_EQ(to_launcher_policy(always).initial_delay, std::chrono::milliseconds(500));
}

TEST_F(RunPlanTest, WallClockHasNoLockstep) {
  settings_.clock = mission::ClockMode::wall;
  const RunPlan plan = plan_run(parse(kMission), settings_);
  EXPECT_FALSE(plan.lockstep);
  EXPECT_TRUE(plan.lockstep_members.empty());
  for (const auto& m : plan.modules) {
    EXPECT_FALSE(m.lockstep);
    const auto& argv = m.process.argv;
    EXPECT_EQ(std::find(argv.begin(), argv.end(), "--modules"), argv.end());
    const auto clock = std::find(argv.begin(), argv.end(), "--clock");
    ASSERT_NE(clock, argv.end());
    EXPECT_EQ(*(clock + 1), "wall");
  }
}

TEST_F(RunPlanTest, TheSeedOnTheCommandLineWinsThenTheSimsParameterThenTheMissions) {
  settings_.seed = 42;
  EXPECT_EQ(plan_run(parse(kMission), settings_).find("sim")->process.argv.back(),
            R"({"dt":0.01,"seed":42})");
  std::string own = kMission;
  own.replace(own.find("{dt: 0.01}"), 10, "{seed: 9}");
  EXPECT_EQ(plan_run(parse(own), settings_).seed, 42);
  settings_.seed.reset();
  const RunPlan plan = plan_run(parse(own), settings_);
  EXPECT_EQ(plan.seed, 9);
  EXPECT_EQ(plan.find("sim")->process.argv.back(), R"({"seed":9})");
}

TEST_F(RunPlanTest, BinariesAreLookedUpInBinThenPathAndPathsRelativeToTheMission) {
  bin_.add("path/hibre-only-in-path");
  bin_.add("path/hibre-base");  // shadowed by bin/
  bin_.add("bin/not-executable", false);
  bin_.add("path/not-executable");
  const std::string base = bin_.dir();
  auto find = [&](const std::string& b) {
    return find_binary(b, base, settings_.bin_dir, settings_.path_env);
  };
  EXPECT_EQ(find("hibre-base"), bin_.dir("bin/hibre-base"));
  EXPECT_EQ(find("hibre-only-in-path"), bin_.dir("path/hibre-only-in-path"));
  EXPECT_EQ(find("not-executable"), bin_.dir("path/not-executable"));
  EXPECT_EQ(find("./bin/hibre-sick"), bin_.dir("bin/hibre-sick"));
  EXPECT_EQ(find(bin_.dir("bin/hibre-sim")), bin_.dir("bin/hibre-sim"));
  EXPECT_EQ(find("hibre-nothing"), std::nullopt);
  EXPECT_EQ(find("bin/not-executable"), std::nullopt);
  EXPECT_EQ(find("bin"), std::nullopt) << "a folder is not a program";
  EXPECT_EQ(find(""), std::nullopt);
}

// A refusal names the file and line of what is wrong.
void expect_refused(const std::function<void()>& f, int line, const std::string& words) {
  try {
    f();
    ADD_FAILURE() << "not refused; expected: " << words;
  } catch (const MissionError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST_F(RunPlanTest, RefusalsComeWithTheLine) {
  std::string missing = kMission;
  missing.replace(missing.find("hibre-sick"), 10, "hibre-sikc");
  expect_refused([&] { plan_run(parse(missing), settings_); }, 11,
                 "modules[2].binary: 'hibre-sikc': not found in");

  const std::string no_sim = R"(world: empty_room
timeout_s: 60
clock: sim
modules:
  - {name: base, binary: hibre-base}
tasks:
  - {module: base, service: Stop, timeout_s: 1}
)";
  expect_refused([&] { plan_run(parse(no_sim), settings_); }, 3, "needs a module named 'sim'");
  settings_.clock = mission::ClockMode::wall;
  EXPECT_NO_THROW(plan_run(parse(no_sim), settings_)) << "the wall clock needs no clock source";

  std::string named = kMission;
  named.replace(named.find("name: sick"), 10, "name: supervisor");
  expect_refused([&] { plan_run(parse(named), settings_); }, 11, "the supervisor's own name");

  std::string restarting_sim = kMission;
  restarting_sim.replace(restarting_sim.find("parameters: {dt: 0.01}"), 22, "restart: always");
  expect_refused([&] { plan_run(parse(restarting_sim), settings_); }, 5,
                 "the simulator cannot be restarted");
}

TEST_F(RunPlanTest, TheShippedMissionsPlanWithTheirOwnWorlds) {
  for (const char* b : {"bin/hibre-tracker", "bin/hibre-servo", "bin/hibre-avoid", "bin/hibre-pancomp", "bin/hibre-lines"})
    bin_.add(b);
  for (const char* name : {"drive-square", "fig05", "fig12", "fig14", "demo"}) {
    const mission::Mission m =
        mission::parse_mission_file(std::string(HIBRE_MISSIONS_DIR) + "/" + name + ".yaml");
    RunSettings s = settings_;
    s.world_file = mission::resolve_world(m, HIBRE_WORLDS_DIR);
    const RunPlan plan = plan_run(m, s);
    EXPECT_TRUE(plan.lockstep) << name;
    EXPECT_EQ(plan.modules.back().name, "sim") << name;
    EXPECT_EQ(plan.lockstep_members.back(), "supervisor") << name;
    EXPECT_EQ(plan.seed, m.seed) << name;
  }
}

}  // namespace
}  // namespace hibre::supervisor
