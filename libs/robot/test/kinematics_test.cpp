// The camera Jacobian against finite differences of the forward kinematics,
// the paper's eq. 13 and eq. 15, and hand-worked cases.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "robot/kinematics.hpp"

namespace hibre::robot {
namespace {

Geometry random_geometry(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Geometry g;
  g.wheel_radius = 0.05 + 0.15 * u(rng);
  g.half_axle = 0.1 + 0.3 * u(rng);
  g.pan_axis_forward = -0.3 + 0.6 * u(rng);
  g.camera_forward = -0.2 + 0.4 * u(rng);
  g.camera_left = -0.2 + 0.4 * u(rng);
  g.camera_height = 0.2 + 1.3 * u(rng);
  return g;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& w) { return {w(2, 1), w(0, 2), w(1, 0)}; }

// The camera's body screw (v, omega) when the configuration moves along
// (x, y, theta, pan) + eps * rates, by central differences: v = R^T dp/dt,
// [omega]x = R^T dR/dt. Independent of camera_jacobian: it only uses world_T_camera.
Eigen::Matrix<double, 6, 1> screw_by_finite_differences(const Geometry& g, const BasePose& p,
                                                        double pan, const Eigen::Vector4d& rates) {
  const double eps = 1e-6;
  auto at = [&](double e) {
    const BasePose q{p.x + e * rates[0], p.y + e * rates[1], p.theta + e * rates[2]};
    return world_T_camera(g, q, pan + e * rates[3]);
  };
  const Eigen::Isometry3d t0 = at(0), tp = at(eps), tm = at(-eps);
  const Eigen::Matrix3d rt = t0.rotation().transpose();
  Eigen::Matrix<double, 6, 1> screw;
  screw.head<3>() = rt * (tp.translation() - tm.translation()) / (2 * eps);
  screw.tail<3>() = vee(rt * (tp.rotation() - tm.rotation()) / (2 * eps));
  return screw;
}

// Configuration rates from wheel speeds by eq. 13; its 4th row is the camera's
// heading rate theta_r_dot + q_pl, so the pan joint's own rate is q_pl.
Eigen::Vector4d configuration_rates(const Geometry& g, double theta, const Eigen::Vector3d& qdot) {
  const Eigen::Vector4d r = eq13_matrix(g, theta) * qdot;
  return {r[0], r[1], r[2], r[3] - r[2]};
}

TEST(RobotCameraJacobian, MatchesFiniteDifferencesOfForwardKinematics) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 500; ++trial) {
    const Geometry g = random_geometry(rng);
    const BasePose pose{5 * u(rng), 5 * u(rng), M_PI * u(rng)};
    const double pan = M_PI * u(rng);
    const Eigen::Vector3d qdot(5 * u(rng), 5 * u(rng), 2 * u(rng));
    const Eigen::Matrix<double, 6, 1> expected =
        screw_by_finite_differences(g, pose, pan, configuration_rates(g, pose.theta, qdot));
    const Eigen::Matrix<double, 6, 1> got = camera_jacobian(g, pan) * qdot;
    ASSERT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-6)
        << "trial " << trial << "\n got " << got.transpose() << "\n fd  " << expected.transpose();
  }
}

TEST(RobotCameraJacobian, TwistFormAgreesWithWheelForm) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const Geometry g = random_geometry(rng);
    const double pan = M_PI * u(rng);
    const BaseTwist t{u(rng), 2 * u(rng), u(rng)};
    const WheelCommand w = to_wheels(g, t);
    const Eigen::Matrix<double, 6, 1> a =
        camera_jacobian_twist(g, pan) * Eigen::Vector3d(t.v, t.omega, t.pan_rate);
    const Eigen::Matrix<double, 6, 1> b = camera_jacobian(g, pan) * Eigen::Vector3d(w.q_ri, w.q_le, w.q_pl);
    ASSERT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(RobotTwist, WheelsRoundTripAndEq13) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const Geometry g = random_geometry(rng);
    const WheelCommand q{5 * u(rng), 5 * u(rng), u(rng)};
    const BaseTwist t = to_twist(g, q);
    const WheelCommand back = to_wheels(g, t);
    EXPECT_NEAR(back.q_ri, q.q_ri, 1e-12);
    EXPECT_NEAR(back.q_le, q.q_le, 1e-12);
    EXPECT_EQ(back.q_pl, q.q_pl);
    // Eq. 13: the base's velocity is v along its heading, its rotation omega.
    const double theta = M_PI * u(rng);
    const Eigen::Vector4d rates = eq13_matrix(g, theta) * Eigen::Vector3d(q.q_ri, q.q_le, q.q_pl);
    EXPECT_NEAR(rates[0], t.v * std::cos(theta), 1e-12);
    EXPECT_NEAR(rates[1], t.v * std::sin(theta), 1e-12);
    EXPECT_NEAR(rates[2], t.omega, 1e-12);
    EXPECT_NEAR(rates[3], t.omega + q.q_pl, 1e-12);
  }
}

TEST(RobotTwist, RightWheelFasterTurnsLeft) {
  Geometry g;
  g.wheel_radius = 0.1;
  g.half_axle = 0.25;
  const BaseTwist t = to_twist(g, {2.0, 1.0, 0});
  EXPECT_DOUBLE_EQ(t.v, 0.15);              // r (2 + 1) / 2
  EXPECT_DOUBLE_EQ(t.omega, 0.1 / 0.5);     // r (2 - 1) / (2 DY), counter-clockwise
}

TEST(RobotForwardKinematics, HandWorkedPose) {
  Geometry g;
  g.pan_axis_forward = 0.2;
  g.camera_forward = 0.1;
  g.camera_left = 0.05;
  g.camera_height = 1.0;
  // Base at (1, 2) facing +y, pan 90 degrees: the camera looks along -x.
  const Eigen::Isometry3d t = world_T_camera(g, {1, 2, M_PI / 2}, M_PI / 2);
  // Pan axis at (1, 2.2); the camera 0.1 ahead along -x and 0.05 to its left (-y).
  EXPECT_LT((t.translation() - Eigen::Vector3d(0.9, 2.15, 1.0)).norm(), 1e-12);
  EXPECT_LT((t.rotation().col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);  // optical axis
  EXPECT_LT((t.rotation().col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);  // y down
  EXPECT_LT((t.rotation().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);   // x right of -x is +y
}

TEST(RobotCameraJacobian, HandWorkedScrews) {
  Geometry g;
  g.pan_axis_forward = 0.3;
  g.camera_forward = 0;
  g.camera_left = 0;
  // Pan 0, pure forward motion: the camera moves along its optical axis.
  Eigen::Matrix<double, 6, 1> s = camera_jacobian_twist(g, 0) * Eigen::Vector3d(1, 0, 0);
  EXPECT_LT((s - (Eigen::Matrix<double, 6, 1>() << 0, 0, 1, 0, 0, 0).finished()).norm(), 1e-12);
  // Pan 0, turning left at 1 rad/s: the camera, 0.3 ahead of C, moves left
  // (our -x) at 0.3 m/s and turns about its up axis (our -y).
  s = camera_jacobian_twist(g, 0) * Eigen::Vector3d(0, 1, 0);
  EXPECT_LT((s - (Eigen::Matrix<double, 6, 1>() << -0.3, 0, 0, 0, -1, 0).finished()).norm(), 1e-12);
  // Pan 90 degrees left, forward motion: the base's forward is the camera's right.
  s = camera_jacobian_twist(g, M_PI / 2) * Eigen::Vector3d(1, 0, 0);
  EXPECT_LT((s - (Eigen::Matrix<double, 6, 1>() << 1, 0, 0, 0, 0, 0).finished()).norm(), 1e-12);
}

Eigen::Matrix<double, 6, 6> paper_screw_R_ours() {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = paper_R_ours();
  m.bottomRightCorner<3, 3>() = paper_R_ours();
  return m;
}

TEST(RobotPaperEq15, HoldsAfterAxisPermutationExceptItsMisprintedRow) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Geometry g = random_geometry(rng);
    const double pan = M_PI * u(rng);
    const Eigen::Matrix<double, 6, 3> ours_in_paper_axes = paper_screw_R_ours() * camera_jacobian(g, pan);
    Eigen::Matrix<double, 6, 3> printed = paper_eq15_as_printed(g, pan);
    for (int row : {0, 2, 3, 4, 5}) {
      ASSERT_LT((ours_in_paper_axes.row(row) - printed.row(row)).norm(), 1e-12) << "row " << row;
    }
    // Row 2 (paper Y) as printed has the q_ri and q_le columns swapped.
    printed.row(1).head<2>() = printed.row(1).head<2>().reverse().eval();
    ASSERT_LT((ours_in_paper_axes.row(1) - printed.row(1)).norm(), 1e-12);
  }
}

TEST(RobotPaperEq15, PrintedRowTwoIsNotARigidMotion) {
  // The misprint is real: the literal row disagrees with finite differences.
  Geometry g;
  g.pan_axis_forward = 0.2;
  g.camera_forward = 0.1;
  const double pan = 0.3;
  const Eigen::Vector3d qdot(1.0, 0.2, 0);
  const Eigen::Matrix<double, 6, 1> fd =
      paper_screw_R_ours() * screw_by_finite_differences(g, {0, 0, 0}, pan, configuration_rates(g, 0, qdot));
  const Eigen::Matrix<double, 6, 1> printed = paper_eq15_as_printed(g, pan) * qdot;
  EXPECT_GT(std::abs(printed[1] - fd[1]), 0.01);
  EXPECT_NEAR(printed[2], fd[2], 1e-6);
}

}  // namespace
}  // namespace hibre::robot
