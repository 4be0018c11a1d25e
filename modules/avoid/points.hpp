#pragma once
// Obstacle points in the base frame: from a laser scan (hibre.scan_t's
// fields), and from a short memory of earlier scans for what the laser no
// longer sees (a 180-degree laser cannot see the flank a turning rectangle
// sweeps), plus the footprint's distance to a point.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "avoid/config.hpp"
#include "robot/kinematics.hpp"

namespace hibre::avoid {

using Vec2 = Eigen::Vector2d;

// A scan as the sick driver posts it: beam i at angle_min + i * angle_increment
// in the laser frame; invalid beams (valid[i] == 0) carry no obstacle, and a
// valid range at or beyond range_max means nothing was hit.
struct ScanView {
  const float* ranges = nullptr;
  const int8_t* valid = nullptr;  // may be null: all valid
  int n = 0;
  double angle_min = 0, angle_increment = 0, range_max = 0;
};

// The footprint's outline, for distances: a circle or a convex-or-not polygon (B frame).
class Outline {
 public:
  explicit Outline(const robot::Footprint& f);
  // Distance from p to the outline's area (0 inside) and the unit vector from
  // the outline's nearest point toward p (the direction p repels along, reversed).
  double distance(const Vec2& p, Vec2* away = nullptr) const;
  // The same, negative inside (minus the depth to the nearest edge): a
  // point inside still has a distance that grows as the footprint leaves it.
  double signed_distance(const Vec2& p) const;
  bool contains(const Vec2& p) const;
  double bounding_radius() const { return bounding_radius_; }
  double half_width() const { return half_width_; }
  double front() const { return front_; }  // largest x
  double back() const { return back_; }    // smallest x (< 0 behind C)

 private:
  double radius_ = 0;
  std::vector<Vec2> polygon_;
  double bounding_radius_ = 0, half_width_ = 0, front_ = 0, back_ = 0;
};

// The beams' unit directions in the base frame, computed once per scan
// geometry (every scan of a laser has the same), not once per scan.
struct BeamTable {
  int n = -1;
  double angle_min = 0, angle_increment = 0, yaw = 0;
  std::vector<double> cos, sin;
};

// Valid hits of a scan in the base frame, appended to `out`. Throws
// std::invalid_argument for a scan whose angles or size are unusable.
void scan_points(const ScanView& scan, const LaserMount& mount, std::vector<Vec2>& out);
void scan_points(const ScanView& scan, const LaserMount& mount, BeamTable& table, std::vector<Vec2>& out);

// Points kept in the odometry frame from earlier scans, within a radius of the
// robot, and only where the current scan does not look (there it is the truth).
class PointMemory {
 public:
  // Replaces the memory: keeps old points within radius that lie outside the
  // current laser's field of view, adds the current scan's points within radius.
  void update(const robot::BasePose& odom, const std::vector<Vec2>& scan_base, const LaserMount& mount,
              double fov_min, double fov_max, double radius, int max_points);
  // The remembered points that are not in the current scan, in the base frame at `odom`.
  void recalled(const robot::BasePose& odom, std::vector<Vec2>& out) const;
  size_t size() const { return points_.size(); }
  void clear() { points_.clear(); }

 private:
  std::vector<Vec2> points_;     // odometry frame
  std::vector<uint8_t> recent_;  // 1: came from the latest scan (already in it)
  std::vector<Vec2> kept_;       // scratch, reused
  std::vector<uint8_t> kept_recent_;
  // One point per 4 cm cell of the odometry frame: a flank seen by 40 scans a
  // second would otherwise be remembered 40 times a second. Open addressing
  // in a fixed table, cleared per update (no allocation).
  static constexpr int kTable = 4096;
  std::vector<int64_t> cells_ = std::vector<int64_t>(kTable);
  bool first_in_cell(const Vec2& odom_point);
};

}  // namespace hibre::avoid
