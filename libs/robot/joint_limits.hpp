#pragma once
// The limits of the robot's joints (its two wheels and the pan), read from
// its geometry in one place: the base driver enforces them (modules/base,
// keeping the curvature) and the simulated motors saturate at them
// (sim/app, each motor on its own), so that the two never disagree on a
// limit, however differently they apply it.
#include <string>

#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"

namespace hibre::robot {

struct JointLimits {
  double wheel_speed_max = 0;  // |q_ri|, |q_le| (rad/s)
  double wheel_accel_max = 0;  // per wheel (rad/s^2)
  double pan_rate_max = 0;     // |q_pl| (rad/s)
  double pan_min = 0;          // pan angle range (rad)
  double pan_max = 0;
};

// The robot's physical limits.
JointLimits joint_limits(const Geometry& g);

// Throws std::invalid_argument "<who>: 'wheel_speed_max' must be finite and
// > 0, got 0" for the first of the three rates that is not (the pan angle
// range is left to the caller: the motors do not enforce it).
void validate_rates(const JointLimits& l, const std::string& who);

// Whether the three joint velocities are finite (a NaN from a faulty sender is not).
bool finite(const WheelCommand& q);

}  // namespace hibre::robot
