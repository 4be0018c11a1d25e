#include "servo/line_interaction.hpp"

#include <cmath>
#include <stdexcept>

#include "robot/kinematics.hpp"

namespace hibre::servo {

Eigen::Matrix<double, 2, 6> line_interaction(const ImageLine& line, const CameraPlane& p) {
  if (!std::isfinite(line.rho) || !std::isfinite(line.theta) || !std::isfinite(p.A) || !std::isfinite(p.B) ||
      !std::isfinite(p.C) || !std::isfinite(p.D))
    throw std::invalid_argument("line interaction: a value is not finite");
  if (std::abs(p.D) < 1e-12)
    throw std::invalid_argument("line interaction: the line's plane passes through the optical centre (D = 0)");
  const double rho = line.rho, co = std::cos(line.theta), si = std::sin(line.theta);
  // Chaumette's line (Espiau, Chaumette, Rives 1992), as vpFeatureLine writes it.
  const double lambda_theta = (p.A * si - p.B * co) / p.D;
  const double lambda_rho = (p.C + rho * p.A * co + rho * p.B * si) / p.D;
  Eigen::Matrix<double, 2, 6> L;
  L << lambda_rho * co, lambda_rho * si, -lambda_rho * rho, (1 + rho * rho) * si, -(1 + rho * rho) * co, 0,
      lambda_theta * co, lambda_theta * si, -lambda_theta * rho, -rho * co, -rho * si, -1;
  return L;
}

Eigen::Matrix<double, 2, 3> line_task_jacobian(const robot::Geometry& g, double pan, const ImageLine& line) {
  return line_interaction(line, floor_plane(g, pan)) * robot::camera_jacobian_twist(g, pan);
}

}  // namespace hibre::servo
