#include "robot/floor_view.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "robot/kinematics.hpp"

namespace hibre::robot {

namespace {

// A plane n . P + D = 0 given in the base frame, expressed in the camera frame:
// P_base = R P_cam + t, so (R^T n) . P_cam + (n . t + D) = 0.
CameraPlane to_camera(const Eigen::Isometry3d& base_T_camera, const Eigen::Vector3d& n, double D) {
  const Eigen::Vector3d nc = base_T_camera.rotation().transpose() * n;
  return {nc.x(), nc.y(), nc.z(), n.dot(base_T_camera.translation()) + D};
}

}  // namespace

ImageLine same_line_nearest(const ImageLine& line, const ImageLine& reference) {
  const ImageLine flipped{-line.rho, wrap_angle(line.theta + M_PI)};
  const ImageLine kept{line.rho, wrap_angle(line.theta)};
  const double dk = std::abs(wrap_angle(kept.theta - reference.theta));
  const double df = std::abs(wrap_angle(flipped.theta - reference.theta));
  return df < dk ? flipped : kept;
}

CameraPlane floor_plane(const Geometry& g, double pan) {
  return to_camera(base_T_camera(g, pan), Eigen::Vector3d::UnitZ(), 0);
}

ImageLine project_floor_line(const Geometry& g, double pan, const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
  if (!p.allFinite() || !d.allFinite() || d.norm() < 1e-12)
    throw std::invalid_argument("floor line: its point and direction must be finite, the direction non-zero");
  const Eigen::Isometry3d T = base_T_camera(g, pan);
  // The line as vpLine holds it: the floor, and the vertical plane through it.
  const CameraPlane p1 = to_camera(T, Eigen::Vector3d::UnitZ(), 0);
  const Eigen::Vector3d n2(-d.y(), d.x(), 0);
  const CameraPlane p2 = to_camera(T, n2, -n2.dot(Eigen::Vector3d(p.x(), p.y(), 0)));
  // vpLine::projection: the plane through the optical centre is D1 p2 - D2 p1.
  const double a = p2.A * p1.D - p1.A * p2.D, b = p2.B * p1.D - p1.B * p2.D, c = p2.C * p1.D - p1.C * p2.D;
  const double s = std::hypot(a, b);
  if (s < 1e-12) throw std::invalid_argument("floor line: it projects to no line (it passes through the camera)");
  return {-c / s, std::atan2(b, a)};
}

std::optional<FloorLine> floor_line_of(const Geometry& g, double pan, const ImageLine& line) {
  const Eigen::Isometry3d T = base_T_camera(g, pan);
  // The plane through the optical centre that projects to the line, in B.
  const Eigen::Vector3d m = T.rotation() * Eigen::Vector3d(std::cos(line.theta), std::sin(line.theta), -line.rho);
  const Eigen::Vector2d mxy(m.x(), m.y());
  const double k = mxy.squaredNorm();
  if (!(k > 1e-24)) return std::nullopt;  // the horizon: parallel to the floor
  // Its trace on the floor z = 0: m . (X, Y, 0) = m . t.
  FloorLine f;
  const double offset = m.dot(T.translation());
  f.point = offset * mxy / k;
  f.direction = Eigen::Vector2d(-m.y(), m.x()) / std::sqrt(k);
  f.distance = f.point.norm();
  return f;
}

std::optional<Eigen::Vector2d> floor_point_of(const Geometry& g, double pan, double x, double y) {
  const Eigen::Isometry3d T = base_T_camera(g, pan);
  const Eigen::Vector3d ray = T.rotation() * Eigen::Vector3d(x, y, 1);
  if (!ray.allFinite() || !(ray.z() < -1e-12)) return std::nullopt;  // at or above the horizon
  const Eigen::Vector3d P = T.translation() + (-T.translation().z() / ray.z()) * ray;
  return Eigen::Vector2d(P.x(), P.y());
}

}  // namespace hibre::robot
