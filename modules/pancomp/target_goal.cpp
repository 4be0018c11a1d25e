#include "pancomp/target_goal.hpp"

#include <cmath>

namespace hibre::pancomp {

namespace {
// Mean distance of the points from their centroid, and the centroid.
double spread(const Eigen::VectorXd& s, Eigen::Vector2d& centroid) {
  const Eigen::Index n = s.size() / 2;
  centroid.setZero();
  for (Eigen::Index i = 0; i < n; ++i) centroid += s.segment<2>(2 * i);
  centroid /= static_cast<double>(n);
  double d = 0;
  for (Eigen::Index i = 0; i < n; ++i) d += (s.segment<2>(2 * i) - centroid).norm();
  return d / static_cast<double>(n);
}
Eigen::Vector2d dir(double a) { return {std::cos(a), std::sin(a)}; }
}  // namespace

std::optional<TargetGoal> target_goal(const robot::Geometry& g, const robot::BasePose& odom, double pan,
                                      const Eigen::VectorXd& s, const Eigen::VectorXd& s_star, double z_star) {
  if (s.size() < 4 || s.size() % 2 != 0 || s.size() != s_star.size() || !s.allFinite() || !s_star.allFinite() ||
      !(z_star > 0) || !std::isfinite(odom.x) || !std::isfinite(odom.y) || !std::isfinite(odom.theta) ||
      !std::isfinite(pan))
    return std::nullopt;
  Eigen::Vector2d c, c_star;
  const double size = spread(s, c), size_star = spread(s_star, c_star);
  if (!(size > 1e-9) || !(size_star > 1e-9)) return std::nullopt;
  const double depth = z_star * size_star / size;
  // The camera in the odometry frame (robot/geometry.hpp's frames): the pan
  // axis DX ahead of C, the optical centre (a, b) in the pan frame; its x
  // axis (image right) is the pan frame's -y.
  const double heading = odom.theta + pan;
  const Eigen::Vector2d C(odom.x, odom.y);
  const Eigen::Vector2d camera = C + g.pan_axis_forward * dir(odom.theta) + g.camera_forward * dir(heading) +
                                 g.camera_left * dir(heading + M_PI / 2);
  const Eigen::Vector2d target = camera + depth * dir(heading) + depth * c.x() * dir(heading - M_PI / 2);
  const Eigen::Vector2d toward = (target - camera).normalized();
  TargetGoal out;
  out.target = target;
  out.depth = depth;
  out.goal = target - (z_star + g.pan_axis_forward + g.camera_forward) * toward;
  return out;
}

}  // namespace hibre::pancomp
