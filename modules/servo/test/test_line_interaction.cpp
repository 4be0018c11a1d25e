// The line feature of follow-wall (line_interaction.hpp) against ViSP: the
// interaction matrix (vpFeatureLine::interaction) on several lines and pan
// angles, and the task Jacobian L J against finite differences of the
// projection while the robot moves (eq. 13-15 through world_T_camera). The
// projection itself is the robot's (libs/robot/test/floor_view_test.cpp).
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/visual_features/vpFeatureLine.h>

#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "servo/line_interaction.hpp"
#include "visp_oracle.hpp"

namespace hibre::servo {
namespace {

struct Case {
  Eigen::Vector2d p, d;  // floor line in the base frame
  double pan;
};

// Walls on both sides at 0.5-2 m, along or across the base's heading, seen
// at pan angles from -1.4 to 1.4 rad, on hibre2bis and an offset camera.
std::vector<Case> cases() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Case> out;
  for (int k = 0; k < 60; ++k) {
    const double side = k % 2 ? 1 : -1;
    const double heading = 0.6 * u(rng) + (k % 5 == 0 ? M_PI / 2 : 0);
    out.push_back({Eigen::Vector2d(2 * u(rng), side * (1.25 + 0.75 * u(rng))),
                   Eigen::Vector2d(std::cos(heading), std::sin(heading)), 1.4 * u(rng)});
  }
  return out;
}

TEST(LineInteraction, MatchesVpFeatureLine) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  for (const Case& c : cases()) {
    const ImageLine s = project_floor_line(g, c.pan, c.p, c.d);
    const CameraPlane P = floor_plane(g, c.pan);
    vpFeatureLine f;
    f.buildFrom(s.rho, s.theta, P.A, P.B, P.C, P.D);
    const Eigen::MatrixXd visp = test::to_eigen(f.interaction());
    const Eigen::Matrix<double, 2, 6> ours = line_interaction(s, P);
    EXPECT_LT((ours - visp).cwiseAbs().maxCoeff(), 1e-9);
    // Either representative of the line gives the same matrix up to the sign of rho's row.
    const ImageLine flipped{-s.rho, s.theta + M_PI};
    const Eigen::Matrix<double, 2, 6> other = line_interaction(flipped, P);
    EXPECT_LT((other.row(0) + ours.row(0)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((other.row(1) - ours.row(1)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// d(rho, theta)/dt of a fixed floor line while the robot moves with the
// twist (v, omega, pan_rate): central differences of its projection from
// the moved camera against line_task_jacobian * twist.
TEST(LineInteraction, TaskJacobianPredictsTheLineMotion) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 1e-6;
  for (const Case& c : cases()) {
    const Eigen::Vector3d twist(u(rng), u(rng), u(rng));
    auto seen_after = [&](double t) {
      // The base moved by (v t, 0) then turned by omega t (first order is enough);
      // the line expressed in the moved base frame.
      const double th = twist(1) * t;
      const Eigen::Vector2d origin(twist(0) * t, 0);
      const Eigen::Rotation2Dd R(th);
      const Eigen::Vector2d p = R.inverse() * (c.p - origin);
      const Eigen::Vector2d d = R.inverse() * c.d;
      return project_floor_line(g, c.pan + twist(2) * t, p, d);
    };
    const ImageLine s0 = project_floor_line(g, c.pan, c.p, c.d);
    const ImageLine a = same_line_nearest(seen_after(dt), s0), b = same_line_nearest(seen_after(-dt), s0);
    const Eigen::Vector2d s_dot((a.rho - b.rho) / (2 * dt), wrap_angle(a.theta - b.theta) / (2 * dt));
    const Eigen::Vector2d predicted = line_task_jacobian(g, c.pan, s0) * twist;
    EXPECT_LT((predicted - s_dot).cwiseAbs().maxCoeff(), 1e-5) << "pan " << c.pan;
  }
}

TEST(LineInteraction, RefusesUnusableInput) {
  EXPECT_THROW(line_interaction({0.1, 0.2}, {0, 1, 0, 0}), std::invalid_argument);
  EXPECT_THROW(line_interaction({NAN, 0.2}, {0, 1, 0, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::servo
