#include "servo/wall_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>

namespace hibre::servo {

const char* to_string(WallSide side) { return side == WallSide::left ? "left" : "right"; }

WallSide wall_side_from_string(const std::string& name) {
  if (name == "left") return WallSide::left;
  if (name == "right") return WallSide::right;
  throw std::invalid_argument("side: must be left or right, got '" + name + "'");
}

ImageLine wall_line_goal(const robot::Geometry& g, WallSide side, double distance, double pan) {
  if (!(distance > 0) || !std::isfinite(distance) || !std::isfinite(pan))
    throw std::invalid_argument("wall distance must be > 0 and the pan finite");
  const double y = side == WallSide::left ? distance : -distance;  // B: y to the left
  return project_floor_line(g, pan, Eigen::Vector2d(0, y), Eigen::Vector2d(1, 0));
}

FollowWallOutput follow_wall_law(const robot::Geometry& g, const FollowWallInput& in) {
  if (!std::isfinite(in.s.rho) || !std::isfinite(in.s.theta) || !std::isfinite(in.s_star.rho) ||
      !std::isfinite(in.s_star.theta) || !std::isfinite(in.pan) || !std::isfinite(in.speed))
    throw std::invalid_argument("follow-wall: a line, the pan or the speed is not finite");
  if (!(in.lambda.minCoeff() > 0) || !in.lambda.allFinite() || !(in.omega_max > 0) || !(in.pan_rate_max > 0))
    throw std::invalid_argument("follow-wall: gains and limits must be > 0");
  FollowWallOutput out;
  const ImageLine s = same_line_nearest(in.s, in.s_star);
  out.error = Eigen::Vector2d(s.rho - in.s_star.rho, wrap_angle(s.theta - in.s_star.theta));
  const Eigen::Matrix<double, 2, 3> LJ = line_task_jacobian(g, in.pan, s);
  const Eigen::Matrix2d LJ2 = LJ.rightCols<2>();
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(LJ2, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector2d sv = svd.singularValues();
  out.inverse_condition = sv(0) > 0 ? sv(1) / sv(0) : 0;
  out.twist(0) = in.speed;
  if (out.inverse_condition < in.min_inverse_condition) {
    out.singular = true;
    return out;
  }
  const Eigen::Vector2d wanted = -(in.lambda.asDiagonal() * out.error + LJ.col(0) * in.speed);
  Eigen::Vector2d rot = svd.solve(wanted);
  // One factor for both, so that the pair keeps the direction the law asks for.
  out.scale = std::min({1.0, in.omega_max / std::max(std::abs(rot(0)), 1e-300),
                        in.pan_rate_max / std::max(std::abs(rot(1)), 1e-300)});
  rot *= out.scale;
  out.twist(1) = rot(0);
  out.twist(2) = rot(1);
  return out;
}

}  // namespace hibre::servo
