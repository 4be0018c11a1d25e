#pragma once
// The robot's motors as the simulator plays them, a pure core: what the wheels
// and the pan really do with a command, whatever sent it (the base driver, a
// test, `hibre publish`). Real motors saturate:
//  - a wheel never turns faster than wheel_speed_max (each motor on its own:
//    a saturated motor does not know about the other one, so a curve asked
//    beyond the limit flattens; keeping the curvature is the driver's job);
//  - a wheel never changes speed faster than wheel_accel_max (its torque and
//    the robot's inertia), speeding up or slowing down, stops included;
//  - the pan never turns faster than pan_rate_max (its angle stops at pan_min
//    and pan_max: world::integrate).
// And they have a safety of their own, below the driver's watchdog: without a
// command for timeout_s they stop (at the acceleration limit, as a motor does).
//
// Why the acceleration limit is a budget over a window rather than a cap per
// step: a driver that respects the limit sends, every period T of its own, a
// speed step of up to wheel_accel_max * T, and real motors follow it within
// that period. Simulated at a finer step dt, a cap of wheel_accel_max * dt per
// step would stretch each of those steps over T / dt simulator steps: it would
// change how a well-behaved driver moves the robot. So each wheel may change
// its speed by up to wheel_accel_max * window at once, and that budget refills
// at wheel_accel_max per second: over any time L a wheel's speed changes by at
// most wheel_accel_max * (L + window), so a wild command (1e300 rad/s) ramps
// at the limit, and a driver whose period is at most the window is never
// altered.
#include <array>
#include <cstdint>

#include "robot/geometry.hpp"
#include "robot/joint_limits.hpp"
#include "robot/kinematics.hpp"

namespace hibre::sim {

// The robot's joint limits (libs/robot, those the base driver enforces; the
// pan's angle range is world::integrate's), and the motors' own.
struct MotorLimits : robot::JointLimits {
  double accel_window_s = 0.01;  // the acceleration budget's window (see above)
  double timeout_s = 0.5;        // no command for this long: the motors stop
};

// The robot's physical limits, with the simulator's window and timeout.
MotorLimits motor_limits(const robot::Geometry& g, double accel_window_s, double timeout_s);

// Throws std::invalid_argument naming the first field that is not finite and > 0.
void validate(const MotorLimits& l);

class Motors {
 public:
  explicit Motors(const MotorLimits& limits);  // throws std::invalid_argument (validate)

  // The command received at time utime (us). One that is not finite is
  // refused (false): the motors keep the last one, and its age.
  bool command(const robot::WheelCommand& q, int64_t utime);
  const robot::WheelCommand& commanded() const { return command_; }

  // The joint velocities over the step of dt seconds that starts at utime:
  // the last command while it is fresh (else a stop), within the limits.
  robot::WheelCommand step(int64_t utime, double dt);
  // What the last step applied.
  const robot::WheelCommand& applied() const { return applied_; }
  const MotorLimits& limits() const { return limits_; }

 private:
  MotorLimits limits_;
  robot::WheelCommand command_;
  int64_t command_utime_ = -1;        // when the last command came; -1: never
  robot::WheelCommand applied_;
  std::array<double, 2> budget_{};    // right, left: speed change allowed now (rad/s)
};

}  // namespace hibre::sim
