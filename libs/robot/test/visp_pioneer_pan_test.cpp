// The pioneer_pan preset against ViSP's vpPioneerPan: the same camera
// Jacobian (cVe * eJe) and the same camera pose on the base, for random pan angles.
#include <random>

#include <gtest/gtest.h>
#include <visp3/robot/vpPioneerPan.h>

#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"

namespace hibre::robot {
namespace {

// Exposes the frames vpPioneerPan keeps protected, to compare poses too.
class PioneerPanFrames : public vpPioneerPan {
 public:
  vpHomogeneousMatrix mobile_T_camera(double q) {
    set_pMe(q);
    return mMp_ * pMe_ * cMe_.inverse();
  }
};

// ViSP's inputs are (v, w, q1_dot) with q1 turning clockwise: q_pl = -q1_dot.
Eigen::Matrix<double, 6, 3> ours_for_visp_inputs(const Geometry& g, double q_visp) {
  const Eigen::Vector3d flip(1, 1, -1);
  return camera_jacobian_twist(g, -q_visp) * flip.asDiagonal();
}

TEST(RobotPioneerPanPreset, JacobianEqualsVispCveTimesEje) {
  const Geometry g = load_preset("pioneer_pan");
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    const double q = angle(rng);
    vpPioneerPan robot;
    robot.set_eJe(q);
    const vpMatrix visp = robot.get_cVe() * robot.get_eJe();
    ASSERT_EQ(visp.getRows(), 6u);
    ASSERT_EQ(visp.getCols(), 3u);
    const Eigen::Matrix<double, 6, 3> ours = ours_for_visp_inputs(g, q);
    // Through the wheels too: (v, w, q1_dot) -> wheel speeds -> camera_jacobian.
    Eigen::Matrix3d wheels_from_visp;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d in = Eigen::Vector3d::Zero();
      in[k] = 1;
      const WheelCommand w = to_wheels(g, {in[0], in[1], -in[2]});
      wheels_from_visp.col(k) << w.q_ri, w.q_le, w.q_pl;
    }
    const Eigen::Matrix<double, 6, 3> ours_via_wheels = camera_jacobian(g, -q) * wheels_from_visp;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 3; ++j) {
        ASSERT_NEAR(ours(i, j), visp[i][j], 1e-9) << "q " << q << " at (" << i << "," << j << ")";
        ASSERT_NEAR(ours_via_wheels(i, j), visp[i][j], 1e-9) << "q " << q;
      }
    }
  }
}

TEST(RobotPioneerPanPreset, CameraPoseEqualsVispFrames) {
  const Geometry g = load_preset("pioneer_pan");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  PioneerPanFrames robot;
  for (int trial = 0; trial < 100; ++trial) {
    const double q = angle(rng);
    const vpHomogeneousMatrix visp = robot.mobile_T_camera(q);
    const Eigen::Isometry3d ours = base_T_camera(g, -q);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) ASSERT_NEAR(ours.matrix()(i, j), visp[i][j], 1e-12) << "q " << q;
    }
  }
}

}  // namespace
}  // namespace hibre::robot
