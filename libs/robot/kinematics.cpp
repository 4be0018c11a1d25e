#include "robot/kinematics.hpp"

#include <cmath>

namespace hibre::robot {

BaseTwist to_twist(const Geometry& g, const WheelCommand& q) {
  const double r = g.wheel_radius, dy = g.half_axle;
  return {r / 2 * (q.q_ri + q.q_le), r / (2 * dy) * (q.q_ri - q.q_le), q.q_pl};
}

WheelCommand to_wheels(const Geometry& g, const BaseTwist& t) {
  const double r = g.wheel_radius, dy = g.half_axle;
  return {(t.v + dy * t.omega) / r, (t.v - dy * t.omega) / r, t.pan_rate};
}

Eigen::Matrix<double, 4, 3> eq13_matrix(const Geometry& g, double theta) {
  const double r = g.wheel_radius, dy = g.half_axle;
  const double c = r / 2 * std::cos(theta), s = r / 2 * std::sin(theta), w = r / (2 * dy);
  Eigen::Matrix<double, 4, 3> m;
  m << c, c, 0,  //
      s, s, 0,   //
      w, -w, 0,  //
      w, -w, 1;
  return m;
}

Eigen::Isometry3d world_T_base(const BasePose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(pose.x, pose.y, 0));
  t.rotate(Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Isometry3d base_T_camera(const Geometry& g, double pan) {
  // Camera axes in P: x right = -y_P, y down = -z_P, z optical axis = x_P.
  Eigen::Matrix3d pan_R_camera;
  pan_R_camera << 0, 0, 1,  //
      -1, 0, 0,             //
      0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(g.pan_axis_forward, 0, 0));
  t.rotate(Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(g.camera_forward, g.camera_left, g.camera_height));
  t.rotate(pan_R_camera);
  return t;
}

Eigen::Isometry3d world_T_camera(const Geometry& g, const BasePose& pose, double pan) {
  return world_T_base(pose) * base_T_camera(g, pan);
}

// Derivation, in P's horizontal axes f (optical axis) and l (left): the optical
// centre sits at DX e_base + a f + b l from C. The base's translation v e_base
// gives (v cos pan) f - (v sin pan) l; a rotation rate W about a vertical axis
// through point A moves a point p by W z x (p - A), with z x f = l, z x l = -f.
// Base rotation (omega, about C) and pan (q_pl, about the pan axis) give
//   f: v cos pan + omega (DX sin pan - b) - b q_pl
//   l: -v sin pan + omega (DX cos pan + a) + a q_pl
// and the camera turns at omega + q_pl about the vertical, which is our -y.
Eigen::Matrix<double, 6, 3> camera_jacobian_twist(const Geometry& g, double pan) {
  const double c = std::cos(pan), s = std::sin(pan);
  const double dx = g.pan_axis_forward, a = g.camera_forward, b = g.camera_left;
  Eigen::Matrix<double, 6, 3> j = Eigen::Matrix<double, 6, 3>::Zero();
  // v_x (right) = -l component.
  j(0, 0) = s;
  j(0, 1) = -(dx * c + a);
  j(0, 2) = -a;
  // v_z (optical axis) = f component.
  j(2, 0) = c;
  j(2, 1) = dx * s - b;
  j(2, 2) = -b;
  // omega_y (down) = -(omega + q_pl).
  j(4, 1) = -1;
  j(4, 2) = -1;
  return j;
}

Eigen::Matrix<double, 6, 3> camera_jacobian(const Geometry& g, double pan) {
  // d(v, omega, pan_rate) / d(q_ri, q_le, q_pl), from to_twist.
  const double r = g.wheel_radius, dy = g.half_axle;
  Eigen::Matrix3d twist_from_wheels;
  twist_from_wheels << r / 2, r / 2, 0,  //
      r / (2 * dy), -r / (2 * dy), 0,    //
      0, 0, 1;
  return camera_jacobian_twist(g, pan) * twist_from_wheels;
}

Eigen::Matrix3d paper_R_ours() {
  Eigen::Matrix3d p;
  p << 0, 1, 0,  //
      -1, 0, 0,  //
      0, 0, 1;
  return p;
}

Eigen::Matrix<double, 6, 3> paper_eq15_as_printed(const Geometry& g, double pan) {
  const double r = g.wheel_radius, dy = g.half_axle, dx = g.pan_axis_forward;
  const double a = g.camera_forward, b = g.camera_left;
  const double c = std::cos(pan), s = std::sin(pan);
  Eigen::Matrix<double, 6, 3> j = Eigen::Matrix<double, 6, 3>::Zero();
  // Rows 1, 5, 6 are printed "0 & 0 & 0 & 0" (one entry too many): zeros.
  j(1, 0) = -r / 2 * (s + dx / dy * c + a / dy);
  j(1, 1) = -r / 2 * (s - dx / dy * c - a / dy);
  j(1, 2) = a;
  j(2, 0) = r / 2 * (c + dx / dy * s - b / dy);
  j(2, 1) = r / 2 * (c - dx / dy * s + b / dy);
  j(2, 2) = -b;
  j(3, 0) = -r / (2 * dy);
  j(3, 1) = r / (2 * dy);
  j(3, 2) = -1;
  return j;
}

}  // namespace hibre::robot
