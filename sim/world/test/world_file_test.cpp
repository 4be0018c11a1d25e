// World files: the examples load, and malformed files give errors naming the
// file, the line and what is wrong.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "strict_yaml/error.hpp"
#include "world/collision.hpp"
#include "world/world_file.hpp"

namespace hibre::world {
namespace {

const std::string kWorlds = HIBRE_WORLDS_DIR;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

void expect_error(const std::string& name, const std::string& text, int line, const std::string& says) {
  const std::string path = write(name + ".yaml", text);
  try {
    load_world(path);
    FAIL() << name << ": no error";
  } catch (const strict_yaml::Error& e) {
    EXPECT_EQ(e.where().file, path) << name;
    EXPECT_EQ(e.where().line, line) << name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << name << ": " << e.what();
  }
}

const std::string kRobot = "robot:\n  preset: hibre2bis\n  start: {x: 0, y: 0}\n";  // lines 1-3

TEST(WorldFile, ExamplesLoad) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kWorlds)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const World w = load_world(entry.path().string());
    const ObstacleMap map = build_obstacle_map(w);
    EXPECT_FALSE(collides(map, w.robot.geometry.footprint, w.robot.start));
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
}

TEST(WorldFile, ReadsEveryKind) {
  const World w = load_world(kWorlds + "/cluttered.yaml");
  EXPECT_EQ(w.name, "cluttered");
  EXPECT_EQ(w.walls.size(), 4u);
  EXPECT_EQ(w.circles.size(), 3u);
  EXPECT_EQ(w.polygons.size(), 2u);
  EXPECT_EQ(w.polygons[0].vertices.size(), 8u);
  EXPECT_GT(signed_area(w.polygons[0].vertices), 0);  // stored counter-clockwise
  EXPECT_EQ(w.circles[1].circle.radius, 0.35);
  EXPECT_EQ(w.circles[1].gray, 100);
  ASSERT_EQ(w.targets.size(), 1u);
  EXPECT_EQ(w.targets[0].dots.size(), 4u);
  EXPECT_EQ(w.robot.geometry.name, "hibre2bis");
  EXPECT_EQ(w.robot.start.x, -3.5);
  const World barn = load_world(kWorlds + "/barn_0.yaml");
  ASSERT_TRUE(barn.barn.has_value());
  EXPECT_EQ(barn.barn->index, 0);
  ASSERT_TRUE(barn.goal.has_value());
  EXPECT_EQ(barn.goal->position, Vec2(-2.25, 13.0));
  EXPECT_EQ(barn.robot.geometry.name, "pioneer_pan");
}

TEST(WorldFile, BarnGridsPathIsRelativeToTheWorldFile) {
  // A world in another folder, next to its own copy of the grids.
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "barn_relative";
  std::filesystem::create_directories(dir / "data");
  std::filesystem::copy_file(kWorlds + "/barn/barn_grids_300.txt", dir / "data/grids.txt",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "w.yaml") << "robot:\n  preset: pioneer_pan\n  start: {x: -2.25, y: 3.0, theta: 1.57}\n"
                                   "barn: {grids: data/grids.txt, world: 7, containment: false}\n";
  const World w = load_world((dir / "w.yaml").string());
  EXPECT_EQ(w.barn->grids_file, (dir / "data/grids.txt").lexically_normal().string());
  EXPECT_GT(w.circles.size(), 60u);  // at least the two wall rows
}

TEST(WorldFile, ErrorsNameFileLineAndProblem) {
  expect_error("unknown_top", kRobot + "wals: []\n", 4, "unknown key 'wals'");
  // A misspelt required key is named as such, not as the key it hides
  // ("'circles[0]' is missing the field 'radius'" before).
  expect_error("misspelt_required", kRobot + "circles:\n  - {centre: [1, 1], radus: 0.2}\n", 5,
               "circles[0]: unknown key 'radus' (did you mean 'radius'?)");
  expect_error("unknown_nested", kRobot + "circles:\n  - {centre: [1, 1], radius: 0.2, colour: 3}\n", 5,
               "circles[0]: unknown key 'colour'");
  expect_error("wrong_type", kRobot + "circles:\n  - centre: [1, 1]\n    radius: big\n", 6,
               "circles[0].radius: expected a number");
  expect_error("negative_radius", kRobot + "circles:\n  - {centre: [1, 1], radius: -0.2}\n", 5,
               "circles[0].radius: must be > 0");
  expect_error("nan", kRobot + "circles:\n  - {centre: [1, .nan], radius: 0.2}\n", 5, "must be finite");
  expect_error("missing", kRobot + "walls:\n  - {from: [1, 1], thickness: 0.1}\n", 5,
               "walls[0]: missing required key 'to'");
  expect_error("no_robot", "walls: []\n", 1, "missing required key 'robot'");
  expect_error("gray_range", kRobot + "circles:\n  - {centre: [1, 1], radius: 0.2, gray: 300}\n", 5,
               "must be in [0, 255]");
  expect_error("invisible_wall", kRobot + "appearance: {floor_gray: 60}\nwalls:\n  - {from: [1, 1], to: [2, 1], gray: 70}\n",
               6, "wall/floor boundary must be visible");
  expect_error("bow_tie", kRobot + "polygons:\n  - {vertices: [[2, 2], [3, 3], [3, 2], [2, 3]]}\n", 5,
               "simple polygon");
  expect_error("start_in_collision", kRobot + "circles:\n  - {centre: [0.1, 0], radius: 0.2}\n", 3,
               "robot.start: puts the robot's footprint in collision with the cylinder");
  expect_error("bad_preset", "robot:\n  preset: no_such_robot\n  start: {x: 0, y: 0}\n", 2, "no_such_robot");
  expect_error("pan_limit", "robot:\n  preset: hibre2bis\n  start: {x: 0, y: 0, pan: 4}\n", 3,
               "outside the robot's pan limits");
  expect_error("barn_missing_world", kRobot + "barn: {grids: " + kWorlds + "/barn/barn_grids_300.txt, world: 300}\n",
               4, "no BARN world 300");
  expect_error("barn_missing_file", kRobot + "barn: {grids: nowhere.txt, world: 0}\n", 4, "cannot open");
  expect_error("dot_off_plate",
               kRobot + "targets:\n  - {centre: [3, 0, 1], yaw: 0, width: 0.2, height: 0.2, dots: {spacing: 0.3}}\n", 5,
               "does not fit on the plate");
  expect_error("plate_underground", kRobot + "targets:\n  - {centre: [3, 0, 0.1], yaw: 0}\n", 5, "below the floor");
  expect_error("duplicate", kRobot + "circles: []\ncircles: []\n", 5, "key 'circles' appears twice");
  expect_error("not_a_list", kRobot + "circles: {centre: [1, 1]}\n", 4, "circles: expected a list");
  expect_error("syntax", kRobot + "circles: [\n", 5, "YAML syntax error");
}

// Issue 9, defect 7: whatever is wrong with a world, the loader says so, with
// the file and the line, before anything starts.
TEST(WorldFile, BadWorldsAreRefusedBeforeAnythingStarts) {
  expect_error("nan_start", "robot:\n  preset: hibre2bis\n  start: {x: .nan, y: 0}\n", 3, "must be finite");
  expect_error("inf_theta", "robot:\n  preset: hibre2bis\n  start: {x: 0, y: 0, theta: -.inf}\n", 3,
               "must be finite");
  expect_error("nan_wall", kRobot + "walls:\n  - {from: [.nan, 1], to: [2, 1]}\n", 5, "must be finite");
  expect_error("inf_yaw", kRobot + "targets:\n  - {centre: [3, 0, 1], yaw: .inf}\n", 5, "must be finite");
  expect_error("nan_goal", kRobot + "goal: {position: [1, .NaN]}\n", 4, "must be finite");
  expect_error("nan_gray", kRobot + "circles:\n  - {centre: [1, 1], radius: 0.2, gray: .nan}\n", 5,
               "circles[0].gray: expected an integer");
  expect_error("inside_wall", kRobot + "walls:\n  - {from: [-1, 0], to: [1, 0], thickness: 0.2}\n", 3,
               "in collision with walls[0]");
  expect_error("missing_preset", "robot:\n  start: {x: 0, y: 0}\n  preset: nobody\n", 3, "no usable robot preset");
  expect_error("zero_target", kRobot + "targets:\n  - {centre: [3, 0, 1], yaw: 0, width: 0}\n", 5,
               "targets[0].width: must be > 0");
  expect_error("zero_dots", kRobot + "targets:\n  - {centre: [3, 0, 1], yaw: 0, dots: {spacing: 0}}\n", 5,
               "targets[0].dots.spacing: must be > 0");
  expect_error("zero_dot_radius", kRobot + "targets:\n  - {centre: [3, 0, 1], yaw: 0, dots: {radius: 0}}\n", 5,
               "must be > 0");
  expect_error("point_wall", kRobot + "walls:\n  - {from: [2, 1], to: [2, 1]}\n", 5, "walls[0].to: must differ");
  expect_error("thin_wall", kRobot + "walls:\n  - {from: [2, 1], to: [3, 1], thickness: 0}\n", 5, "must be > 0");
  expect_error("flat_wall", kRobot + "walls:\n  - {from: [2, 1], to: [3, 1], height: -1}\n", 5, "must be > 0");
  expect_error("flat_polygon", kRobot + "polygons:\n  - {vertices: [[2, 0], [3, 0], [4, 0]]}\n", 5, "simple polygon");
  expect_error("zero_circle", kRobot + "circles:\n  - {centre: [1, 1], radius: 0}\n", 5, "must be > 0");
  expect_error("zero_goal", kRobot + "goal: {position: [1, 1], radius: 0}\n", 4, "must be > 0");
  // Finite, but absurd: a typo for a coordinate.
  expect_error("far_start", "robot:\n  preset: hibre2bis\n  start: {x: 0, y: 1e30}\n", 3,
               "robot.start.y: is more than 10000 m");
  expect_error("far_wall", kRobot + "walls:\n  - {from: [0, 1], to: [1e300, 1]}\n", 5, "walls[0].to: is more than");
  expect_error("far_polygon", kRobot + "polygons:\n  - {vertices: [[2, 0], [3e5, 0], [3, 1]]}\n", 5, "within 10 km");
  expect_error("huge_circle", kRobot + "circles:\n  - {centre: [1, 1], radius: 1e299}\n", 5, "circles[0].radius: ");
  expect_error("far_target", kRobot + "targets:\n  - {centre: [-2e4, 0, 1], yaw: 0}\n", 5, "targets[0].centre: ");
  expect_error("far_goal", kRobot + "goal: {position: [1, 1e5]}\n", 4, "goal.position: ");
}

TEST(WorldFile, AnEmptyFileIsRefused) {
  expect_error("empty", "", 1, "is empty");
  expect_error("blank", "\n   \n", 1, "is empty");
  expect_error("only_comments", "# a world, some day\n", 1, "is empty");
  expect_error("scalar", "hello\n", 1, "must be a mapping");
  expect_error("list", "- robot\n", 1, "must be a mapping");
}

TEST(WorldFile, AHugeFileIsRefusedUnread) {
  // 100 MB of a valid-looking world: refused from its size, not parsed.
  const std::string path = ::testing::TempDir() + "/huge.yaml";
  {
    std::ofstream f(path);
    f << kRobot << "circles:\n";
    const std::string line = "  - {centre: [100, 100], radius: 0.1}\n";
    for (std::size_t n = 0; n * line.size() < 100u << 20; ++n) f << line;
  }
  try {
    load_world(path);
    FAIL() << "no error";
  } catch (const strict_yaml::Error& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(std::string(e.what()).find("MB"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(WorldFile, ARobotOutsideItsWallsIsAWarning) {
  const std::string room = "walls:\n"  // lines 4-8: a closed 4 m x 4 m room around the origin
                           "  - {from: [-2, -2], to: [2, -2]}\n"
                           "  - {from: [2, -2], to: [2, 2]}\n"
                           "  - {from: [2, 2], to: [-2, 2]}\n"
                           "  - {from: [-2, 2], to: [-2, -2]}\n";
  const World inside = load_world(write("inside.yaml", kRobot + room));
  EXPECT_TRUE(inside.warnings.empty()) << inside.warnings.front();
  const std::string outside_robot = "robot:\n  preset: hibre2bis\n  start: {x: 20, y: 0}\n";
  const std::string path = write("outside.yaml", outside_robot + room);
  const World outside = load_world(path);
  ASSERT_EQ(outside.warnings.size(), 1u);
  EXPECT_EQ(outside.warnings[0].rfind(path + ":3:10: robot.start: is not enclosed", 0), 0u) << outside.warnings[0];
  EXPECT_NE(outside.warnings[0].find("not enclosed"), std::string::npos) << outside.warnings[0];
  // A room with a door is open too; a world of obstacles without walls (BARN) is not a room.
  std::string door = room;
  door.replace(door.find("[2, -2], to: [2, 2]"), 19, "[2, -2], to: [2, 1]");
  EXPECT_EQ(load_world(write("door.yaml", kRobot + door)).warnings.size(), 1u);
  EXPECT_TRUE(load_world(kWorlds + "/barn_0.yaml").warnings.empty());
  for (const auto& entry : std::filesystem::directory_iterator(kWorlds)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_TRUE(load_world(entry.path().string()).warnings.empty()) << entry.path();
  }
}

}  // namespace
}  // namespace hibre::world
