#pragma once
// The base's safety layer, a pure core in the spirit of Nav2's collision
// monitor (its "approach" and "slowdown" behaviours): from the laser's raw
// points it caps the wanted wheel command, whatever its source (an input
// command from the servo or avoid, a SetVelocity drive from a user), so that
// the footprint stops before it touches a point.
//
// How: the footprint is swept along the commanded arc (the curvature of the
// wanted command, forward or backward as the command goes); the free length
// is the arc length at which the footprint, grown by stop_margin, first
// contains a point. The speed along the arc is capped to what the base can
// still brake from within that length at its deceleration, less a reaction
// time (the scan is a period or more old, the limiter lags a period), and to
// slowdown_speed while the free length is within slowdown_distance. The cap
// scales both wheels together, so the arc stays the commanded one and the
// sweep stays valid. A rotation in place (no forward speed) is never capped:
// it is how the robot turns away from what stopped it.
//
// The layer only acts when something is near: with nothing within the
// braking length plus slowdown_distance, the command passes unchanged (bit
// for bit), so runs in open worlds do not change.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"

namespace hibre::base {

struct LaserMount {
  double x = 0, y = 0, yaw = 0;  // the laser in the base frame B (m, rad)
};

struct SafetyConfig {
  bool enabled = true;
  double stop_margin = 0.05;        // m: the gap kept between the footprint and a point
  double slowdown_distance = 0.5;   // m of free arc under which the speed is capped to...
  double slowdown_speed = 0.3;      // ...this (m/s at C)
  double reaction_s = 0.1;          // s travelled at the current speed before braking starts
  double scan_timeout_s = 0.5;      // s: an older scan is not used (the layer is inactive)
  LaserMount laser;
};
// Throws std::invalid_argument naming the field that is not finite or out of range.
void validate(const SafetyConfig& c);

// A scan's valid readings as points in B.
std::vector<Eigen::Vector2d> scan_points(const std::vector<float>& ranges, const std::vector<bool>& valid,
                                         double angle_min, double angle_increment, const LaserMount& m);

enum class SafetyState {
  Inactive,  // disabled, or no recent scan: the command passes
  Clear,     // nothing in the way: the command passes
  Slowdown,  // capped, still moving
  Stop,      // capped to zero: contact ahead within the margin
};
const char* to_string(SafetyState s);  // "inactive", "clear", "slowdown", "stop"

struct SafetyVerdict {
  SafetyState state = SafetyState::Inactive;
  double scale = 1;  // applied to both wheels, in [0, 1]
  double free_distance = std::numeric_limits<double>::infinity();  // m along the arc (inf: nothing seen)
};

// Signed distance (m) from p (in B) to the footprint: negative inside.
double footprint_distance(const robot::Footprint& fp, const Eigen::Vector2d& p);

// p (in B) seen from the pose reached after the signed arc length sigma
// along an arc of curvature `curvature` from B's origin: the sweep's frames.
Eigen::Vector2d in_swept_frame(const Eigen::Vector2d& p, double curvature, double sigma);

// The free arc length (m) for a motion of curvature `curvature` (1/m),
// forward (direction +1) or backward (-1), up to horizon; infinity when the
// footprint grown by margin meets no point within it.
double free_arc_length(const robot::Footprint& fp, const std::vector<Eigen::Vector2d>& points,
                       double curvature, int direction, double horizon, double margin);

// The cap for the wanted wheels. speed_now: the speed at C now (m/s, from the
// last command after limits); wheel_accel_max: the limiter's (rad/s^2), which
// sets the braking deceleration at C.
SafetyVerdict check(const robot::Geometry& g, const SafetyConfig& c, const std::vector<Eigen::Vector2d>& points,
                    const robot::WheelCommand& wanted, double speed_now, double wheel_accel_max);

}  // namespace hibre::base
