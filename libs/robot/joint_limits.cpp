#include "robot/joint_limits.hpp"

#include <cmath>
#include <stdexcept>

#include "safe_text/safe_text.hpp"

namespace hibre::robot {

JointLimits joint_limits(const Geometry& g) {
  return {g.wheel_speed_max, g.wheel_accel_max, g.pan_rate_max, g.pan_min, g.pan_max};
}

void validate_rates(const JointLimits& l, const std::string& who) {
  const std::pair<const char*, double> rates[] = {{"wheel_speed_max", l.wheel_speed_max},
                                                  {"wheel_accel_max", l.wheel_accel_max},
                                                  {"pan_rate_max", l.pan_rate_max}};
  for (const auto& [name, v] : rates)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(who + ": '" + name + "' must be finite and > 0, got " + safe_text::number(v));
}

bool finite(const WheelCommand& q) {
  return std::isfinite(q.q_ri) && std::isfinite(q.q_le) && std::isfinite(q.q_pl);
}

}  // namespace hibre::robot
