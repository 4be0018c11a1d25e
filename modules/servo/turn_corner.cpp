#include "servo/turn_corner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "robot/kinematics.hpp"

namespace hibre::servo {

namespace {

double sign_of(WallSide side) { return side == WallSide::left ? 1.0 : -1.0; }
Eigen::Vector2d rot90(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }
double heading_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// Steering onto the straight line through `through` along `dir`, R from it
// on the side away from the wall (sigma: +1 wall on the left).
void steer_line(const CornerPlan& p, const Eigen::Vector2d& dir, const Eigen::Vector3d& pose, double sigma,
                const TurnOptions& o, TurnCommand& c) {
  const Eigen::Vector2d n = sigma * rot90(dir);  // toward the wall
  c.lateral_error = (pose.head<2>() - p.corner).dot(n) + p.radius;
  c.heading_error = wrap_angle(pose.z() - heading_of(dir));
  c.twist(1) = -sigma * o.k_lateral * o.speed * c.lateral_error - o.k_heading * c.heading_error;
}

}  // namespace

const char* to_string(TurnPhase phase) {
  switch (phase) {
    case TurnPhase::approach: return "approach";
    case TurnPhase::arc: return "arc";
    case TurnPhase::exit: return "exit";
  }
  return "?";
}

CornerPlan plan_corner(double heading, const Eigen::Vector2d& corner, const Eigen::Vector2d& wall_direction,
                       WallSide side, double radius, double angle) {
  if (!std::isfinite(heading) || !corner.allFinite() || !wall_direction.allFinite() ||
      wall_direction.norm() < 1e-9)
    throw std::invalid_argument("turn-corner: the corner or the wall's direction is unknown");
  if (!(radius > 0) || !std::isfinite(radius)) throw std::invalid_argument("radius_m: must be > 0");
  if (!(angle > 0 && angle <= M_PI)) throw std::invalid_argument("angle: must be in (0, pi]");
  CornerPlan p;
  p.corner = corner;
  p.wall_dir = wall_direction.normalized();
  if (p.wall_dir.dot(Eigen::Vector2d(std::cos(heading), std::sin(heading))) < 0) p.wall_dir = -p.wall_dir;
  p.side = side;
  p.radius = radius;
  p.angle = angle;
  return p;
}

Eigen::Vector2d next_wall_direction(const CornerPlan& p) {
  return Eigen::Rotation2Dd(sign_of(p.side) * p.angle) * p.wall_dir;
}

TurnCommand turn_corner_step(const CornerPlan& p, const TurnOptions& o, const robot::Geometry& g,
                             const Eigen::Vector3d& pose, double pan, TurnState& st) {
  if (!pose.allFinite() || !std::isfinite(pan)) throw std::invalid_argument("turn-corner: the pose is not finite");
  const double sigma = sign_of(p.side);
  const Eigen::Vector2d rel = pose.head<2>() - p.corner;
  TurnCommand c;
  c.twist(0) = o.speed;
  if (st.phase == TurnPhase::approach && rel.dot(p.wall_dir) >= 0) {
    st.phase = TurnPhase::arc;
    st.swept = 0;
    st.last_bearing = heading_of(rel);
  }
  if (st.phase == TurnPhase::arc) {
    const double bearing = heading_of(rel);
    st.swept += sigma * wrap_angle(bearing - st.last_bearing);
    st.last_bearing = bearing;
    if (st.swept >= p.angle) st.phase = TurnPhase::exit;
  }
  switch (st.phase) {
    case TurnPhase::approach: steer_line(p, p.wall_dir, pose, sigma, o, c); break;
    case TurnPhase::exit: steer_line(p, next_wall_direction(p), pose, sigma, o, c); break;
    case TurnPhase::arc: {
      // About K: counter-clockwise for a left turn; curvature 1/R plus the corrections.
      const double r = std::max(rel.norm(), 1e-6);
      const Eigen::Vector2d tangent = sigma * rot90(rel / r);
      c.lateral_error = p.radius - r;  // inside the circle: toward the wall's end
      c.heading_error = wrap_angle(pose.z() - heading_of(tangent));
      c.twist(1) = sigma * o.speed / p.radius - sigma * o.k_lateral * o.speed * c.lateral_error -
                   o.k_heading * c.heading_error;
      break;
    }
  }
  c.twist(1) = std::clamp(c.twist(1), -o.omega_max, o.omega_max);
  // The pan toward the look-ahead point on the next face, seen from the pan axis.
  const Eigen::Vector2d look = p.corner + o.look_ahead * next_wall_direction(p);
  const Eigen::Vector2d axis =
      pose.head<2>() + g.pan_axis_forward * Eigen::Vector2d(std::cos(pose.z()), std::sin(pose.z()));
  c.pan_target = std::clamp(wrap_angle(heading_of(look - axis) - pose.z()), o.pan_min, o.pan_max);
  c.twist(2) = std::clamp(o.k_pan * (c.pan_target - pan), -o.pan_rate_max, o.pan_rate_max);
  return c;
}

}  // namespace hibre::servo
