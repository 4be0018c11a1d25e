#pragma once
// The robot's true motion: integrates the base pose and the pan angle from the
// joint velocities (the motors' commands), as the simulator's physics.
#include <cstdint>
#include <random>

#include "robot/angle.hpp"
#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"

namespace hibre::world {

struct State {
  double x = 0, y = 0, theta = 0;  // the base (robot::BasePose), theta wrapped to (-pi, pi]
  double pan = 0;                  // pan joint angle (rad), within [pan_min, pan_max]
  // Encoders: how far each wheel turned (rad). Slip makes the floor move less
  // than the wheels, so odometry from these drifts from (x, y, theta).
  double wheel_ri = 0, wheel_le = 0;

  robot::BasePose pose() const { return {x, y, theta}; }
};

// Multiplicative slip per wheel: the wheel's ground speed is factor * r * q.
struct Slip {
  double right = 1, left = 1;
};

// Draws slip factors ~ N(mean, std), clamped to [0, 2], from a seeded generator.
class SlipModel {
 public:
  SlipModel(double mean, double std, uint32_t seed);
  Slip draw();

 private:
  double mean_, std_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Advances the state by dt (s) with constant joint velocities. Exact for
// constant wheel speeds: the base moves along a circular arc (a straight line
// when both ground speeds are equal). The pan stops at its limits, as a joint
// at its mechanical stop would. The joint velocities are not limited here:
// they are what the motors did, within their limits (sim/app/motors.hpp).
// Throws std::invalid_argument for a negative or non-finite dt or command.
State integrate(const robot::Geometry& g, const State& s, const robot::WheelCommand& q, double dt,
                const Slip& slip = {});

// Wraps an angle to (-pi, pi] (robot/angle.hpp).
using robot::wrap_angle;

}  // namespace hibre::world
