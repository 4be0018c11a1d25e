#include "servo/wall_request.hpp"

#include <cmath>
#include <stdexcept>

#include "servo/task_guard.hpp"

namespace hibre::servo {

namespace {

[[noreturn]] void fail(const char* service, const std::string& field, const std::string& what) {
  throw std::invalid_argument(std::string(service) + ": " + field + " " + what);
}

double positive(const char* service, double v, const char* field, bool allow_zero = false) {
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    fail(service, field, "is " + format(v) + ", expected a finite number " + (allow_zero ? ">= 0" : "> 0"));
  return v;
}

WallSide side_of(const char* service, const std::string& side) {
  try {
    return wall_side_from_string(side);
  } catch (const std::invalid_argument&) {
    fail(service, "side", "is '" + side + "', expected left or right");
  }
}

}  // namespace

FollowWallTask make_follow_wall_task(const hibre::follow_wall_t& r) {
  const char* s = "FollowWall";
  FollowWallTask t;
  t.side = side_of(s, r.side);
  t.wall_distance = positive(s, r.wall_distance_m, "wall_distance_m");
  if (!std::isfinite(r.pan) || std::abs(r.pan) > M_PI)
    fail(s, "pan", "is " + format(r.pan) + ", expected in [-pi, pi]");
  t.pan = r.pan;
  t.speed = positive(s, r.speed, "speed");
  if (r.until == "corner") {
    t.until = WallUntil::corner;
    t.distance = positive(s, r.distance_m, "distance_m", true);
    t.corner_ahead = positive(s, r.corner_ahead_m, "corner_ahead_m", true);
  } else if (r.until == "distance") {
    t.until = WallUntil::distance;
    t.distance = positive(s, r.distance_m, "distance_m");
  } else {
    fail(s, "until", "is '" + r.until + "', expected corner or distance");
  }
  t.lambda = {positive(s, r.lambda_rho, "lambda_rho"), positive(s, r.lambda_theta, "lambda_theta")};
  t.ramp_s = positive(s, r.ramp_s, "ramp_s", true);
  t.timeout_s = positive(s, r.timeout_s, "timeout_s");
  return t;
}

TurnCornerTask make_turn_corner_task(const hibre::turn_corner_t& r, const robot::Geometry& g) {
  const char* s = "TurnCorner";
  TurnCornerTask t;
  t.side = side_of(s, r.side);
  t.radius = positive(s, r.radius_m, "radius_m");
  if (!std::isfinite(r.angle) || !(r.angle > 0) || r.angle > M_PI + 1e-9)
    fail(s, "angle", "is " + format(r.angle) + ", expected in (0, pi]");
  t.angle = std::min(r.angle, M_PI);
  t.options.speed = positive(s, r.speed, "speed");
  t.options.look_ahead = positive(s, r.look_ahead_m, "look_ahead_m");
  t.exit_m = positive(s, r.exit_m, "exit_m", true);
  t.timeout_s = positive(s, r.timeout_s, "timeout_s");
  // The base turns at most as fast as its wheels allow at this speed, with a margin.
  const double wheel_v = g.wheel_speed_max * g.wheel_radius;
  if (t.options.speed >= 0.9 * wheel_v)
    fail(s, "speed", "is " + format(t.options.speed) + " m/s, the wheels give at most " + format(wheel_v));
  t.options.omega_max = std::min(1.0, (0.9 * wheel_v - t.options.speed) / g.half_axle);
  t.options.pan_rate_max = g.pan_rate_max;
  t.options.pan_min = g.pan_min;
  t.options.pan_max = g.pan_max;
  return t;
}

}  // namespace hibre::servo
