#include "base/odometry.hpp"

#include <cmath>

namespace hibre::base {

namespace {
// sin(u)/u, with its series near 0 where the quotient loses precision.
double sinc(double u) {
  if (std::abs(u) < 1e-4) return 1 - u * u / 6;
  return std::sin(u) / u;
}
}  // namespace

robot::BasePose integrate_arc(const robot::BasePose& from, double ds, double d_theta) {
  const double chord = ds * sinc(d_theta / 2);
  const double heading = from.theta + d_theta / 2;
  return {from.x + chord * std::cos(heading), from.y + chord * std::sin(heading),
          wrap_angle(from.theta + d_theta)};
}

Odometry::Odometry(const robot::Geometry& g) : wheel_radius_(g.wheel_radius), half_axle_(g.half_axle) {
  robot::validate(g);
}

void Odometry::set_geometry(const robot::Geometry& g) {
  robot::validate(g);
  wheel_radius_ = g.wheel_radius;
  half_axle_ = g.half_axle;
}

bool Odometry::update(double right_wheel_angle, double left_wheel_angle) {
  if (!std::isfinite(right_wheel_angle) || !std::isfinite(left_wheel_angle)) return false;
  if (has_reference_) {
    const double d_ri = right_wheel_angle - last_right_, d_le = left_wheel_angle - last_left_;
    const double ds = wheel_radius_ / 2 * (d_ri + d_le);
    const double d_theta = wheel_radius_ / (2 * half_axle_) * (d_ri - d_le);
    pose_ = integrate_arc(pose_, ds, d_theta);
    distance_ += ds;
  }
  has_reference_ = true;
  last_right_ = right_wheel_angle;
  last_left_ = left_wheel_angle;
  return true;
}

}  // namespace hibre::base
