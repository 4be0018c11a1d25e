#pragma once
// A simulated world as plain data: what world files (sim/worlds/*.yaml, see
// world_file.hpp) describe. World frame: z up, metres, the floor is z = 0.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"
#include "world/obstacle_map.hpp"
#include "world/shapes.hpp"

namespace hibre::world {

// A straight wall: the segment from-to thickened by thickness (a rectangle on
// the floor), extruded to height.
struct Wall {
  Vec2 from{0, 0}, to{1, 0};
  double thickness = 0.1;
  double height = 2.5;
  uint8_t gray = 200;
};

// A solid prism over a simple polygon (stored counter-clockwise).
struct PolygonObstacle {
  std::vector<Vec2> vertices;
  double height = 1.0;
  uint8_t gray = 120;
};

// A vertical cylinder (BARN's obstacles are these, radius 0.075 m).
struct CircleObstacle {
  Circle circle;
  double height = 1.0;
  uint8_t gray = 90;
};

// A visual target: a vertical plate with dots (the paper's 4-point target).
struct TargetDot {
  Vec2 centre{0, 0};  // on the plate as seen from the front: x to the viewer's right, y down (m)
  double radius = 0.02;
  uint8_t gray = 20;
};

struct Target {
  Eigen::Vector3d centre{0, 0, 1};  // the plate's centre in the world (m)
  double yaw = 0;                   // direction the plate faces (its normal, toward the viewer)
  double width = 0.4, height = 0.4;
  uint8_t gray = 240;
  std::vector<TargetDot> dots;
};

struct Appearance {
  uint8_t floor_gray = 60;
  uint8_t background_gray = 150;
};

// Where the robot starts, and which robot.
struct RobotSetup {
  std::string preset = "hibre2bis";  // libs/robot/presets/<preset>.yaml, or:
  std::string file;                  // a geometry file (absolute), when given instead of a preset
  robot::Geometry geometry;          // loaded from the preset or file
  robot::BasePose start;
  double start_pan = 0;
};

// The BARN world a world file loaded, if any (its cylinders are in circles).
struct BarnSource {
  std::string grids_file;  // resolved path
  int index = 0;
  bool containment = true;
};

struct Goal {
  Vec2 position{0, 0};
  double radius = 1.0;
};

struct World {
  std::string name;
  std::string file;  // where it was loaded from ("" if built in code)
  Appearance appearance;
  std::vector<Wall> walls;
  std::vector<PolygonObstacle> polygons;
  std::vector<CircleObstacle> circles;
  std::vector<Target> targets;
  RobotSetup robot;
  std::optional<BarnSource> barn;
  std::optional<Goal> goal;
  // What the loader found doubtful but not wrong ("file:line: what"), for
  // whoever loads the world to print: e.g. a start the walls do not enclose.
  std::vector<std::string> warnings;
};

// The obstacle shapes of a world: circles in world.circles order, then polygons:
// walls' rectangles (world.walls order) followed by world.polygons.
ObstacleMap build_obstacle_map(const World& world, double cell_size = 0);

// Plate frame: x = y cross z, y down, z the plate's normal (see to_scene.hpp).
Eigen::Isometry3d world_T_plate(const Target& target);

}  // namespace hibre::world
