// The shipped missions (supervisor/missions/*.yaml) are valid, drive-square
// drives a closed square, demo equals fig12, and missions and worlds
// are found by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "mission/mission_parser.hpp"
#include "mission/sequencer.hpp"

namespace hibre::mission {
namespace {

namespace fs = std::filesystem;
const std::string kMissions = HIBRE_MISSIONS_DIR;
const std::string kWorlds = HIBRE_WORLDS_DIR;

TEST(Missions, EveryShippedMissionIsValid) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kMissions)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW({
      const Mission m = parse_mission_file(entry.path().string());
      Sequencer s(m);             // the sequencer takes it
      resolve_world(m, kWorlds);  // and its world exists in sim/worlds
    }) << entry.path();
  }
  EXPECT_GE(count, 2);
}

TEST(Missions, DriveSquareClosesASquare) {
  const Mission m = parse_mission_file(find_mission("drive-square", kMissions));
  EXPECT_EQ(m.name, "drive-square");
  EXPECT_EQ(m.world, "empty_room");
  EXPECT_EQ(m.clock, ClockMode::sim);
  std::vector<std::string> modules;
  for (const auto& mod : m.modules) modules.push_back(mod.name);
  EXPECT_EQ(modules, (std::vector<std::string>{"sim", "base", "sick"}));
  ASSERT_TRUE(m.stop);
  EXPECT_EQ(m.stop->module, "base");
  EXPECT_EQ(m.stop->service, "Stop");

  // Integrate the unicycle through the timed requests (exactly: arcs and
  // segments): the ideal robot must come back to its start, heading 2*pi.
  double x = 0, y = 0, th = 0, total_timeouts = 0, path = 0;
  for (const auto& t : m.tasks) {
    ASSERT_EQ(t.request.module, "base");
    ASSERT_EQ(t.request.service, "SetVelocity");
    const double v = t.request.args.at("v"), w = t.request.args.at("w");
    const double d = t.request.args.at("duration_s");
    EXPECT_EQ(t.request.args.at("pan_rate"), 0.0) << t.name;
    EXPECT_GT(t.timeout_s, d) << t.name << ": the timeout must leave time to finish";
    total_timeouts += t.timeout_s;
    path += std::abs(v) * d;
    if (std::abs(w) < 1e-12) {
      x += v * d * std::cos(th);
      y += v * d * std::sin(th);
    } else {
      x += v / w * (std::sin(th + w * d) - std::sin(th));
      y -= v / w * (std::cos(th + w * d) - std::cos(th));
    }
    th += w * d;
  }
  EXPECT_NEAR(x, 0, 1e-6);
  EXPECT_NEAR(y, 0, 1e-6);
  EXPECT_NEAR(th, 2 * M_PI, 1e-6);
  EXPECT_NEAR(path, 4.0, 1e-9) << "four sides of 1 m";
  EXPECT_LE(total_timeouts, m.timeout_s) << "the mission's timeout covers every task's";
  ASSERT_TRUE(m.success.max_final_distance_from_start_m);
}

// The same mission, ignoring what only names or places it.
nlohmann::json essence(const Mission& m) {
  nlohmann::json j;
  j["world"] = m.world;
  j["clock"] = to_string(m.clock);
  j["timeout_s"] = m.timeout_s;
  j["seed"] = m.seed;
  for (const auto& mod : m.modules)
    j["modules"].push_back({mod.name, mod.binary, mod.parameters, to_string(mod.restart.when),
                            mod.restart.max_restarts, mod.restart.initial_delay_s});
  for (const auto& t : m.tasks)
    j["tasks"].push_back(
        {t.name, t.request.module, t.request.service, t.request.args, t.timeout_s});
  j["stop"] = m.stop ? nlohmann::json{m.stop->module, m.stop->service} : nlohmann::json();
  j["default"] = m.on_exception.fallback ? to_string(m.on_exception.fallback->action) : "";
  j["success"] = {m.success.outcome, m.success.max_collisions,
                  m.success.max_final_distance_from_start_m.value_or(-1)};
  return j;
}

TEST(Missions, DemoIsFig14) {
  const Mission demo = parse_mission_file(find_mission("demo", kMissions));
  const Mission fig14 = parse_mission_file(find_mission("fig14", kMissions));
  EXPECT_EQ(demo.name, "demo");
  EXPECT_EQ(essence(demo), essence(fig14));
}

class TempDir {
 public:
  TempDir() {
    std::string t = (fs::temp_directory_path() / "hibre-mission-XXXXXX").string();
    path_ = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path path() const { return path_; }

 private:
  fs::path path_;
};

TEST(Missions, FindByNameOrPath) {
  TempDir dir;
  std::ofstream(dir.path() / "alpha.yaml") << "x: 1\n";
  std::ofstream(dir.path() / "beta.yaml") << "x: 1\n";
  EXPECT_EQ(find_mission("alpha", dir.path().string()), (dir.path() / "alpha.yaml").string());
  EXPECT_EQ(find_mission("beta.yaml", dir.path().string()), (dir.path() / "beta.yaml").string());
  const std::string path = (dir.path() / "alpha.yaml").string();
  EXPECT_EQ(find_mission(path, "/nonexistent"), path);
  try {
    find_mission("gamma", dir.path().string());
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.where().file, "gamma");
    EXPECT_NE(e.message().find("(available: alpha, beta)"), std::string::npos) << e.what();
  }
}

TEST(Missions, WorldsResolveByNameOrRelativePath) {
  TempDir dir;
  fs::create_directories(dir.path() / "worlds");
  fs::create_directories(dir.path() / "missions" / "local");
  std::ofstream(dir.path() / "worlds" / "empty-room.yaml") << "x: 1\n";
  std::ofstream(dir.path() / "missions" / "local" / "room.yaml") << "x: 1\n";
  const std::string worlds = (dir.path() / "worlds").string();
  const std::string missions = (dir.path() / "missions").string();
  auto mission_with = [&](const std::string& world) {
    const std::string file = (dir.path() / "missions" / "m.yaml").string();
    std::ofstream(file) << "world: " << world
                        << "\ntimeout_s: 5\nmodules: [{name: sim, binary: s}]\n"
                           "tasks: [{module: sim, service: S, timeout_s: 1}]\n";
    return parse_mission_file(file);
  };
  EXPECT_EQ(resolve_world(mission_with("empty-room"), worlds),
            (dir.path() / "worlds" / "empty-room.yaml").string());
  EXPECT_EQ(fs::canonical(resolve_world(mission_with("local/room.yaml"), worlds)),
            fs::canonical(dir.path() / "missions" / "local" / "room.yaml"))
      << "a path is relative to the mission file";
  const Mission missing = mission_with("no-such-world");
  try {
    resolve_world(missing, worlds);
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_EQ(e.where().line, 1) << "the world's line";
    EXPECT_NE(e.message().find("no-such-world.yaml"), std::string::npos) << e.what();
  }
  // A world on the command line is relative to the current folder.
  EXPECT_EQ(resolve_world("empty-room", worlds, missions, {"--world", 0, 0}),
            (dir.path() / "worlds" / "empty-room.yaml").string());
  EXPECT_THROW(resolve_world("./nope.yaml", worlds, missions, {"--world", 0, 0}), MissionError);
}

}  // namespace
}  // namespace hibre::mission
