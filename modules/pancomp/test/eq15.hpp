#pragma once
// Test fixture: the paper's eq. 15 (Fig. 11), the 6 x 3 Jacobian of Hibre2Bis
// from (q_ri, q_le, q_pl) to the camera screw, built here from its printed
// entries, so that the pancomp tests do not depend on libs/robot.
//
// Eq. 15 is written in the paper's camera axes: X vertical (the camera "can
// rotate only about ... its X-axis"; the fourth row, omega_X = -(theta_r_dot +
// q_pl), says X points down), Z the optical axis and so Y = Z x X to the left.
// The servo's interaction matrix uses ViSP's axes (x right, y down, z optical),
// so a vector goes from ours to the paper's by P = [0 1 0; -1 0 0; 0 0 1]
// (paper X = our y, paper Y = -our x, paper Z = our z), and
// J_ours = blkdiag(P^T, P^T) J_paper.
//
// As printed, the second row is not a rigid-body Jacobian when the lever arm
// a != 0: the base's rotation enters it with -a, the pan's rotation with +a,
// though both turn the camera about parallel vertical axes (b, in the third
// row, enters both the same way). Swapping the q_ri and q_le entries of that
// row fixes it (libs/robot found the same by finite differences); `rigid`
// selects that corrected form.
#include <cmath>

#include <Eigen/Core>

namespace hibre::pancomp::test {

struct Hibre2BisGeometry {
  double r = 0.1;    // wheel radius (m)
  double DY = 0.25;  // half the distance between the wheels (m)
  double DX = 0.2;   // pan axis ahead of the wheels' midpoint C (m)
  double a = 0.08;   // camera ahead of the pan axis along its optical axis (m)
  double b = 0.03;   // camera to the left of the pan axis (m)
};

// Eq. 15 in the paper's axes; theta_pl is the pan angle.
inline Eigen::Matrix<double, 6, 3> eq15_paper_axes(const Hibre2BisGeometry& g, double theta_pl,
                                                   bool rigid) {
  const double s = std::sin(theta_pl), c = std::cos(theta_pl);
  const double r = g.r, DY = g.DY, DX = g.DX, a = g.a, b = g.b;
  Eigen::Matrix<double, 6, 3> J = Eigen::Matrix<double, 6, 3>::Zero();
  const double row1_ri = -r / 2 * (s + DX / DY * c + a / DY);
  const double row1_le = -r / 2 * (s - DX / DY * c - a / DY);
  J(1, 0) = rigid ? row1_le : row1_ri;
  J(1, 1) = rigid ? row1_ri : row1_le;
  J(1, 2) = a;
  J(2, 0) = r / 2 * (c + DX / DY * s - b / DY);
  J(2, 1) = r / 2 * (c - DX / DY * s + b / DY);
  J(2, 2) = -b;
  J(3, 0) = -r / (2 * DY);
  J(3, 1) = r / (2 * DY);
  J(3, 2) = -1;
  return J;
}

// The same in ViSP's camera axes, ready for L J.
inline Eigen::Matrix<double, 6, 3> eq15_visp_axes(const Hibre2BisGeometry& g, double theta_pl,
                                                  bool rigid) {
  Eigen::Matrix3d P;
  P << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  T.topLeftCorner<3, 3>() = P.transpose();
  T.bottomRightCorner<3, 3>() = P.transpose();
  return T * eq15_paper_axes(g, theta_pl, rigid);
}

}  // namespace hibre::pancomp::test
