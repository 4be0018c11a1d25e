#include "base/limiter.hpp"

#include "safe_text/safe_text.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::base {

namespace {

using robot::finite;
using safe_text::number;

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

void validate(const Limits& l) {
  robot::validate_rates(l, "base limits");
  auto require = [](bool ok, const char* field, double v, const char* what) {
    if (!ok)
      throw std::invalid_argument(std::string("base limits: '") + field + "' " + what + ", got " +
                                  number(v));
  };
  require(std::isfinite(l.pan_min), "pan_min", l.pan_min, "must be finite");
  require(std::isfinite(l.pan_max) && l.pan_max > l.pan_min, "pan_max", l.pan_max,
          "must be finite and > pan_min");
}

std::optional<std::string> check_within(const Limits& wanted, const Limits& physical) {
  struct Field {
    const char* name;
    double wanted, physical;
  };
  const Field fields[] = {
      {"max_wheel_speed", wanted.wheel_speed_max, physical.wheel_speed_max},
      {"max_wheel_accel", wanted.wheel_accel_max, physical.wheel_accel_max},
      {"max_pan_rate", wanted.pan_rate_max, physical.pan_rate_max},
  };
  for (const auto& f : fields) {
    if (!positive_finite(f.wanted))
      return std::string(f.name) + " must be finite and > 0, got " + number(f.wanted);
    if (f.wanted > f.physical)
      return std::string(f.name) + " " + number(f.wanted) + " is above the robot's physical limit " +
             number(f.physical);
  }
  return std::nullopt;
}

robot::WheelCommand clamp_wheel_speed(const robot::WheelCommand& q, double max) {
  const double peak = std::max(std::abs(q.q_ri), std::abs(q.q_le));
  if (peak <= max) return q;
  const double s = max / peak;
  return {q.q_ri * s, q.q_le * s, q.q_pl};
}

robot::WheelCommand limit_wheel_step(const robot::WheelCommand& last,
                                     const robot::WheelCommand& wanted, double max_step) {
  const double d_ri = wanted.q_ri - last.q_ri, d_le = wanted.q_le - last.q_le;
  const double peak = std::max(std::abs(d_ri), std::abs(d_le));
  // Within reach: land on the wanted command exactly (so that a stop ends at 0);
  // the slack keeps sums of steps that are not exact from needing one more.
  if (peak <= max_step * (1 + 1e-9)) return wanted;
  const double s = max_step / peak;
  return {last.q_ri + s * d_ri, last.q_le + s * d_le, wanted.q_pl};
}

double limit_pan_rate(double rate, double pan, const Limits& l, double dt) {
  double hi = l.pan_rate_max, lo = -l.pan_rate_max;
  // The rate that would bring the pan exactly to its limit in this period; a
  // pan already beyond a limit gets 0 there, never a push back toward it.
  hi = std::min(hi, std::max(0.0, (l.pan_max - pan) / dt));
  lo = std::max(lo, std::min(0.0, (l.pan_min - pan) / dt));
  return std::clamp(rate, lo, hi);
}

bool command_is_fresh(double age_s, double watchdog_s) {
  // The tolerance absorbs the rounding of microsecond ages into seconds, so that
  // a command exactly watchdog_s old counts as stale.
  return age_s >= 0 && age_s < watchdog_s - 1e-9;
}

Limiter::Limiter(const Limits& limits) : limits_(limits) { validate(limits_); }

void Limiter::set_limits(const Limits& limits) {
  validate(limits);
  limits_ = limits;
}

robot::WheelCommand Limiter::step(const robot::WheelCommand& wanted, std::optional<double> pan,
                                  double dt) {
  return step(wanted, pan, dt, dt);
}

robot::WheelCommand Limiter::step(const robot::WheelCommand& wanted, std::optional<double> pan, double dt,
                                  double since_s) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("base limiter: the period must be finite and > 0, got " + number(dt));
  if (!(since_s > 0) || !std::isfinite(since_s))
    throw std::invalid_argument("base limiter: the time since the last step must be finite and > 0, got " +
                                number(since_s));
  const robot::WheelCommand target =
      finite(wanted) ? clamp_wheel_speed(wanted, limits_.wheel_speed_max) : robot::WheelCommand{};
  // The speed limit is also a hard cap on what is sent: after SetLimits lowered
  // it, the robot slows down at once rather than at the acceleration limit.
  robot::WheelCommand out = clamp_wheel_speed(
      limit_wheel_step(last_, target, limits_.wheel_accel_max * since_s), limits_.wheel_speed_max);
  out.q_pl = pan && std::isfinite(*pan) ? limit_pan_rate(target.q_pl, *pan, limits_, dt) : 0.0;
  last_ = out;
  return out;
}

}  // namespace hibre::base
