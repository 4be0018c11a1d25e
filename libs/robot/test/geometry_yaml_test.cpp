// Robot geometry files: the presets load, and malformed files give errors
// that name the file, the line and what is wrong.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "robot/geometry_yaml.hpp"
#include "strict_yaml/error.hpp"

namespace hibre::robot {
using strict_yaml::Error;

namespace {

const char* kValid = R"(name: test
wheel_radius: 0.1
half_axle: 0.25
pan_axis_forward: 0.2
camera_forward: 0.05
camera_left: 0.0
camera_height: 1.0
footprint: {radius: 0.3}
wheel_speed_max: 5
wheel_accel_max: 10
pan_min: -2
pan_max: 2
pan_rate_max: 1
)";

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Replaces the line starting with `key:` by `line`.
std::string with_line(const std::string& key, const std::string& line) {
  std::string s = kValid;
  const auto at = s.find(key + ":");
  const auto end = s.find('\n', at);
  return s.replace(at, end - at, line);
}

struct Expected {
  std::string text;
  int line;
  std::string says;
};

void expect_error(const std::string& name, const Expected& e) {
  const std::string path = write(name + ".yaml", e.text);
  try {
    load_geometry(path);
    FAIL() << name << ": no error";
  } catch (const Error& err) {
    EXPECT_EQ(err.where().file, path) << name;
    EXPECT_EQ(err.where().line, e.line) << name << ": " << err.what();
    EXPECT_NE(std::string(err.what()).find(e.says), std::string::npos) << name << ": " << err.what();
    EXPECT_EQ(std::string(err.what()).rfind(path + ":" + std::to_string(e.line) + ":", 0), 0u)
        << err.what();
  }
}

TEST(RobotGeometryYaml, PresetsLoadAndAreValid) {
  for (const char* name : {"hibre2bis", "pioneer_pan"}) {
    const Geometry g = load_preset(name);
    EXPECT_EQ(g.name, name);
    EXPECT_NO_THROW(validate(g));
  }
  const Geometry p = load_preset("pioneer_pan");
  EXPECT_FALSE(p.footprint.is_circle());
  EXPECT_EQ(p.footprint.polygon.size(), 4u);
}

TEST(RobotGeometryYaml, ValidFileReadsEveryField) {
  const Geometry g = load_geometry(write("valid.yaml", kValid));
  EXPECT_EQ(g.wheel_radius, 0.1);
  EXPECT_EQ(g.half_axle, 0.25);
  EXPECT_EQ(g.pan_axis_forward, 0.2);
  EXPECT_EQ(g.camera_forward, 0.05);
  EXPECT_EQ(g.camera_height, 1.0);
  EXPECT_EQ(g.footprint.radius, 0.3);
  EXPECT_EQ(g.pan_min, -2);
  EXPECT_EQ(g.pan_rate_max, 1);
}

TEST(RobotGeometryYaml, ErrorsNameFileLineAndProblem) {
  expect_error("unknown_key", {std::string(kValid) + "wheel_radus: 0.1\n", 14, "unknown key 'wheel_radus'"});
  expect_error("wrong_type", {with_line("half_axle", "half_axle: wide"), 3, "half_axle: expected a number"});
  expect_error("negative", {with_line("wheel_radius", "wheel_radius: -0.1"), 2, "wheel_radius: must be > 0"});
  expect_error("nan", {with_line("camera_height", "camera_height: .nan"), 7, "must be finite"});
  expect_error("missing", {with_line("pan_rate_max", "# no pan rate"), 1, "missing required key 'pan_rate_max'"});
  expect_error("negative_footprint",
               {with_line("footprint", "footprint: {radius: -1}"), 8, "footprint.radius: must be > 0"});
  expect_error("pan_order", {with_line("pan_min", "pan_min: 3"), 11, "pan_min: must be < pan_max"});
  expect_error("bowtie", {with_line("footprint", "footprint:\n  polygon: [[0,0],[3,0],[0,1],[1,1]]"), 9,
                          "not a simple polygon"});
  expect_error("clockwise", {with_line("footprint", "footprint: {polygon: [[0,0],[0,1],[1,1],[1,0]]}"), 8,
                             "counter-clockwise"});
  expect_error("both", {with_line("footprint", "footprint: {radius: 1, polygon: [[0,0],[1,0],[0,1]]}"), 8,
                        "exactly one of"});
  expect_error("short_point", {with_line("footprint", "footprint: {polygon: [[0,0],[1],[0,1]]}"), 8,
                               "footprint.polygon[1]: expected a list of 2 numbers"});
  expect_error("duplicate", {std::string(kValid) + "half_axle: 0.3\n", 14, "key 'half_axle' appears twice"});
  expect_error("syntax", {"wheel_radius: [0.1\n", 2, "YAML syntax error"});
  expect_error("not_a_map", {"- 1\n- 2\n", 1, "expected a map (key: value lines), got a list"});
}

TEST(RobotGeometryYaml, MissingFileAndBadPresetName) {
  EXPECT_THROW(load_geometry("/nonexistent/robot.yaml"), Error);
  EXPECT_THROW(load_preset("../etc/passwd"), std::invalid_argument);
  EXPECT_THROW(load_preset("no_such_robot"), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::robot
