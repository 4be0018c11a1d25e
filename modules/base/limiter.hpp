#pragma once
// The base driver's safety arithmetic, a pure core: wheel speed and
// acceleration limits that keep the path's curvature, pan rate and pan angle
// limits, and the watchdog as a function of a command's age.
//
// Why scale both wheels together: a differential base follows an arc of
// curvature (q_ri - q_le) / (DY (q_ri + q_le)). Clamping each wheel on its own
// changes that ratio, so a robot told to curve would first go straight (the
// slower wheel reaches its target first) and a robot told to stop would swerve.
// Scaling the pair (the speed limit) and moving the pair along the straight
// segment from the last command to the wanted one (the acceleration limit)
// keeps the arc when starting from rest and when stopping.
#include <optional>
#include <string>

#include "robot/geometry.hpp"
#include "robot/joint_limits.hpp"
#include "robot/kinematics.hpp"

namespace hibre::base {

// The limits the driver enforces: the robot's joint limits (libs/robot,
// shared with the simulated motors), or lower ones set by SetLimits.
using Limits = robot::JointLimits;

// The robot's physical limits.
inline Limits limits_of(const robot::Geometry& g) { return robot::joint_limits(g); }

// Throws std::invalid_argument naming the first unusable field (rates and
// accelerations must be finite and > 0, pan_min < pan_max, both finite).
void validate(const Limits& l);

// A reason why `wanted` is not acceptable within `physical` (a rate or
// acceleration that is not finite, not > 0, or above the physical one), or
// nothing. The pan angle range is taken from `physical` and not checked.
std::optional<std::string> check_within(const Limits& wanted, const Limits& physical);

// Scales both wheels by the same factor so that neither exceeds max (keeps
// the curvature). The pan rate is left as it is.
robot::WheelCommand clamp_wheel_speed(const robot::WheelCommand& q, double max);

// Moves the wheels from `last` toward `wanted` by at most max_step on either
// wheel, scaling the step of both together. The pan rate is taken from wanted.
robot::WheelCommand limit_wheel_step(const robot::WheelCommand& last,
                                     const robot::WheelCommand& wanted, double max_step);

// The pan rate allowed at pan angle `pan` for a period of dt: within
// +-pan_rate_max, and never driving the pan past pan_min or pan_max (it stops
// at the limit within the period; from beyond a limit it may only come back).
double limit_pan_rate(double rate, double pan, const Limits& l, double dt);

// The watchdog: a command is fresh while its age (s, from its reception) is
// in [0, watchdog_s). A negative age (a clock that went back) is not fresh.
bool command_is_fresh(double age_s, double watchdog_s);

// The limits applied period after period. It remembers the last command sent,
// from which the acceleration limit counts.
class Limiter {
 public:
  explicit Limiter(const Limits& limits);  // throws std::invalid_argument (validate)

  void set_limits(const Limits& limits);  // throws std::invalid_argument (validate)
  const Limits& limits() const { return limits_; }

  // The command to send for the next dt seconds. pan: the measured pan angle,
  // or nothing when it is not known yet (then the pan does not move, since its
  // angle limits cannot be enforced). A wanted command that is not finite is
  // taken as a stop. dt must be finite and > 0 (std::invalid_argument).
  // since_s: the time since the last step, from which the acceleration limit
  // counts (a step triggered by a command comes sooner than a period); the
  // pan's angle limits count on dt, the longest the command stays in force.
  robot::WheelCommand step(const robot::WheelCommand& wanted, std::optional<double> pan, double dt);
  robot::WheelCommand step(const robot::WheelCommand& wanted, std::optional<double> pan, double dt,
                           double since_s);

  // Forgets the last command: the next step starts from rest (an immediate stop).
  void reset() { last_ = {}; }
  const robot::WheelCommand& last() const { return last_; }
  bool at_rest() const { return last_.q_ri == 0 && last_.q_le == 0 && last_.q_pl == 0; }

 private:
  Limits limits_;
  robot::WheelCommand last_;
};

}  // namespace hibre::base
