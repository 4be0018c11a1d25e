#pragma once
// Kinematics of the robot of Section V: the base (eq. 13) and the camera's
// Jacobian (eq. 14-15). Frames are those of geometry.hpp.
//
// Camera axes. hibre uses ViSP's camera frame everywhere: x right, y down,
// z along the optical axis. The paper's eq. 15 uses a camera frame whose X is
// vertical (the camera "cannot translate along its own X-axis" and "can rotate
// only about ... its X-axis"). Reading eq. 15's fourth row, omega_X =
// -(theta_r_dot + q_pl), the paper's X points down; with Z the optical axis,
// its Y = Z x X points to the camera's left. So, for any vector:
//
//     paper X =  ours y   (down)
//     paper Y = -ours x   (left)
//     paper Z =  ours z   (optical axis)
//
// i.e. v_paper = P v_ours with P = paper_R_ours() = [0 1 0; -1 0 0; 0 0 1], and
// J_paper = blkdiag(P, P) J_ours for the screw (v, omega).
//
// A misprint in eq. 15. Its second row (paper Y, i.e. our -x) reads
//   -r/2 (sin + DX/DY cos + a/DY) q_ri  -  r/2 (sin - DX/DY cos - a/DY) q_le  +  a q_pl,
// i.e. -v sin(pan) - omega (DX cos + a) + a q_pl. Base rotation (omega) and pan
// rotation (q_pl) turn the camera about parallel vertical axes, so the lever arm
// a must enter both with the same sign, as b does in the third row. The rigid-
// body answer, which finite differences of world_T_camera confirm, has the
// q_ri and q_le columns of that row swapped:
//   -v sin(pan) + omega (DX cos + a) + a q_pl.
// Rows 1, 3, 4, 5, 6 of eq. 15 hold as printed. paper_eq15_as_printed() returns
// the literal matrix so that tests can show both facts.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/geometry.hpp"

namespace hibre::robot {

struct BasePose {
  double x = 0, y = 0;  // C in the world (m)
  double theta = 0;     // heading of the base's x axis (rad, counter-clockwise from world x)
};

// Joint velocities, the paper's q_dot = (q_ri, q_le, q_pl): right and left wheel
// speeds (rad/s, positive drives the robot forward) and the pan joint's rate (rad/s).
struct WheelCommand {
  double q_ri = 0, q_le = 0, q_pl = 0;
};

// The same motion as the base's forward speed v (m/s) and rotation rate omega
// (rad/s, counter-clockwise) plus the pan rate: the inputs of a unicycle model.
struct BaseTwist {
  double v = 0, omega = 0, pan_rate = 0;
};

BaseTwist to_twist(const Geometry& g, const WheelCommand& q);
WheelCommand to_wheels(const Geometry& g, const BaseTwist& t);

// Eq. 13: (X_r_dot, Y_r_dot, theta_r_dot, theta_pl_dot) = M(theta) q_dot, where
// theta_pl is the camera's heading in the world, theta_r + pan.
Eigen::Matrix<double, 4, 3> eq13_matrix(const Geometry& g, double theta);

// Forward kinematics.
Eigen::Isometry3d world_T_base(const BasePose& pose);
Eigen::Isometry3d base_T_camera(const Geometry& g, double pan);
Eigen::Isometry3d world_T_camera(const Geometry& g, const BasePose& pose, double pan);

// Eq. 14-15 in our camera axes: the camera's kinematic screw (v, omega), both
// expressed in the camera frame (ViSP's convention: v is the optical centre's
// velocity), is camera_jacobian(g, pan) * (q_ri, q_le, q_pl). It does not depend
// on the base pose. Columns 0-1 are the paper's J_r, column 2 its J_c (eq. 16).
Eigen::Matrix<double, 6, 3> camera_jacobian(const Geometry& g, double pan);

// The same screw for unicycle inputs (v, omega, pan_rate): camera_jacobian * d q / d(v, omega, pan_rate).
Eigen::Matrix<double, 6, 3> camera_jacobian_twist(const Geometry& g, double pan);

// Rotation taking vectors in our camera axes to the paper's (see above).
Eigen::Matrix3d paper_R_ours();

// Eq. 15 exactly as printed (in the paper's camera axes, with its misprint).
Eigen::Matrix<double, 6, 3> paper_eq15_as_printed(const Geometry& g, double pan);

}  // namespace hibre::robot
