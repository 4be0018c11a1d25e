#pragma once
// A SICK LMS200-like 2D laser: beams in the horizontal plane, counter-
// clockwise from -fov/2 (the robot's right) to +fov/2, Gaussian range noise
// from a seeded generator, mounted on the base at (x, y, yaw).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "robot/kinematics.hpp"
#include "world/angular_sweep.hpp"
#include "world/obstacle_map.hpp"

namespace hibre::world {

struct LaserConfig {
  int beams = 361;
  double fov = M_PI;          // rad, first to last beam (0.5 degree steps with 361 beams)
  double max_range = 8.0;     // m
  double noise_std = 0.01;    // m, Gaussian, on hits only; 0 for exact ranges
  double mount_x = 0.0;       // m, in the base frame
  double mount_y = 0.0;
  double mount_yaw = 0.0;     // rad
  uint32_t seed = 1;
};

// Throws std::invalid_argument naming the bad field.
void validate(const LaserConfig& c);
// Reads the keys above (all optional) from a mapping; errors are strict_yaml::Error.
LaserConfig laser_config_from_yaml(const YAML::Node& node, const std::string& file,
                                   const std::string& where = "laser");

struct LaserScan {
  std::vector<double> ranges;  // m; max_range where nothing was hit
  std::vector<uint8_t> hit;    // 1 if the beam hit an obstacle within max_range
  double angle_min = 0, angle_step = 0;  // beam i is at angle_min + i * angle_step in the laser frame
};

class Laser {
 public:
  explicit Laser(const LaserConfig& config);

  // One scan from the base pose; `out` is resized and reused (no allocation
  // once sized). Noise draws advance the generator: scans are reproducible
  // from the seed and the sequence of calls. A Laser keeps scratch buffers:
  // use one per thread.
  void scan(const ObstacleMap& map, const robot::BasePose& base, LaserScan& out);
  // The same without noise (and without touching the generator): each range
  // equals map.raycast(origin, direction, max_range) of its beam exactly.
  void scan_exact(const ObstacleMap& map, const robot::BasePose& base, LaserScan& out);

  // The beams of a scan from this base pose, in the world: origin, and the
  // direction of beam i (what scan_exact casts).
  Vec2 origin(const robot::BasePose& base) const;
  void directions(const robot::BasePose& base, std::vector<Vec2>& out) const;

  const LaserConfig& config() const { return config_; }
  double beam_angle(int i) const { return angle_min_ + i * angle_step_; }

 private:
  LaserConfig config_;
  double angle_min_, angle_step_;
  std::vector<double> cos_, sin_;  // beam directions in the laser frame
  std::vector<Vec2> dirs_;         // in the world, for the current scan
  AngularSweep sweep_;
  // Gaussian draws by Marsaglia's polar method on 32-bit mt19937 outputs:
  // the same numbers with every standard library (std::normal_distribution's
  // algorithm is implementation-defined), and cheaper.
  double standard_normal();
  std::mt19937 rng_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace hibre::world
