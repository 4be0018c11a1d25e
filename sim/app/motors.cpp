#include "app/motors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "safe_text/safe_text.hpp"

namespace hibre::sim {

namespace {

// A driver computes its limits in floating point and lands within a few ulps
// of them (or, like the base, within a slack of 1e-9 of a step): its commands
// must pass unchanged. A millionth of a limit is far below anything physical.
constexpr double kSlack = 1e-6;

double saturate(double q, double max) {
  if (std::abs(q) <= max * (1 + kSlack)) return q;
  return std::copysign(max, q);
}

using robot::finite;

}  // namespace

MotorLimits motor_limits(const robot::Geometry& g, double accel_window_s, double timeout_s) {
  return {robot::joint_limits(g), accel_window_s, timeout_s};
}

void validate(const MotorLimits& l) {
  robot::validate_rates(l, "motor limits");
  const std::pair<const char*, double> own[] = {{"accel_window_s", l.accel_window_s}, {"timeout_s", l.timeout_s}};
  for (const auto& [name, v] : own)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("motor limits: '") + name + "' must be finite and > 0, got " +
                                  safe_text::number(v));
}

// The budgets start full (infinite, cut to the window's at the first step):
// motors at rest follow a first step as large as a later one.
Motors::Motors(const MotorLimits& limits)
    : limits_(limits),
      budget_{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()} {
  validate(limits_);
}

bool Motors::command(const robot::WheelCommand& q, int64_t utime) {
  if (!finite(q)) return false;
  command_ = q;
  command_utime_ = utime;
  return true;
}

robot::WheelCommand Motors::step(int64_t utime, double dt) {
  const bool fresh = command_utime_ >= 0 &&
                     static_cast<double>(utime - command_utime_) <= limits_.timeout_s * 1e6;
  const robot::WheelCommand wanted = fresh ? command_ : robot::WheelCommand{};
  // A step longer than the window refills more than the window holds: the
  // budget is that of the step then.
  const double capacity = limits_.wheel_accel_max * std::max(limits_.accel_window_s, dt);
  auto wheel = [&](double current, double target, double& budget) {
    target = saturate(target, limits_.wheel_speed_max);
    budget = std::min(capacity, budget + limits_.wheel_accel_max * dt);
    const double change = std::abs(target - current);
    if (change <= budget * (1 + kSlack)) {
      budget = std::max(0.0, budget - change);
      return target;  // exactly: a stop ends at 0, a driver's command passes as it is
    }
    const double reached = current + std::copysign(budget, target - current);
    budget = 0;
    return reached;
  };
  applied_.q_ri = wheel(applied_.q_ri, wanted.q_ri, budget_[0]);
  applied_.q_le = wheel(applied_.q_le, wanted.q_le, budget_[1]);
  applied_.q_pl = saturate(wanted.q_pl, limits_.pan_rate_max);
  return applied_;
}

}  // namespace hibre::sim
