// The line feature of follow-wall (line_interaction.hpp) against ViSP: the
// projection of floor lines (vpLine) and the interaction matrix
// (vpFeatureLine::interaction) on several lines and pan angles, and the task
// Jacobian L J against finite differences of the projection while the robot
// moves (eq. 13-15 through world_T_camera).
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpLine.h>
#include <visp3/visual_features/vpFeatureLine.h>

#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "servo/line_interaction.hpp"
#include "visp_oracle.hpp"

namespace hibre::servo {
namespace {

vpHomogeneousMatrix camera_M_base(const robot::Geometry& g, double pan) {
  const Eigen::Matrix4d m = robot::base_T_camera(g, pan).inverse().matrix();
  vpHomogeneousMatrix h;
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) h[i][j] = m(i, j);
  return h;
}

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

TEST(LineInteraction, ProjectionMatchesVpLine) {
  for (const robot::Geometry& g : {robot::load_preset("hibre2bis"), [] {
         robot::Geometry o = robot::load_preset("hibre2bis");
         o.camera_left = 0.07;
         return o;
       }()}) {
    for (const Case& c : cases()) {
      // vpLine: the floor and the vertical plane through the line, in the base frame.
      const Eigen::Vector2d n(-c.d.y(), c.d.x());
      vpLine line;
      line.setWorldCoordinates(0, 0, 1, 0, n.x(), n.y(), 0, -n.dot(c.p));
      line.changeFrame(camera_M_base(g, c.pan));
      line.projection();
      const ImageLine ours = project_floor_line(g, c.pan, c.p, c.d);
      const ImageLine visp = same_line_nearest({line.getRho(), line.getTheta()}, ours);
      EXPECT_NEAR(ours.rho, visp.rho, 1e-9);
      EXPECT_NEAR(wrap_angle(ours.theta - visp.theta), 0, 1e-9);
    }
  }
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

TEST(LineInteraction, FloorPlaneIsTheCameraHeightBelow) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  for (double pan : {-1.0, 0.0, 0.7}) {
    const CameraPlane P = floor_plane(g, pan);
    // The optical axis is level: the floor is y = height (y down), whatever the pan.
    EXPECT_NEAR(P.A, 0, 1e-12);
    EXPECT_NEAR(P.B, -1, 1e-12);
    EXPECT_NEAR(P.C, 0, 1e-12);
    EXPECT_NEAR(P.D, g.camera_height, 1e-12);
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

TEST(LineInteraction, BackProjectionInvertsTheProjection) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  for (const Case& c : cases()) {
    const ImageLine s = project_floor_line(g, c.pan, c.p, c.d);
    const auto f = floor_line_of(g, c.pan, s);
    ASSERT_TRUE(f.has_value());
    const Eigen::Vector2d dir = c.d.normalized();
    const double truth = std::abs(dir.x() * c.p.y() - dir.y() * c.p.x());  // |C to the line|
    EXPECT_NEAR(f->distance, truth, 1e-9);
    EXPECT_NEAR(std::abs(f->direction.dot(dir)), 1, 1e-9);
    // A floor point ahead of the camera comes back from its image.
    const Eigen::Isometry3d T = robot::base_T_camera(g, c.pan);
    const Eigen::Vector3d P = T.inverse() * Eigen::Vector3d(c.p.x(), c.p.y(), 0);
    if (P.z() < 0.3) continue;
    const auto q = floor_point_of(g, c.pan, P.x() / P.z(), P.y() / P.z());
    ASSERT_TRUE(q.has_value());
    EXPECT_LT((*q - c.p).norm(), 1e-9);
  }
  EXPECT_FALSE(floor_point_of(g, 0.3, 0.1, -0.2).has_value());  // above the horizon
}

TEST(LineInteraction, RefusesUnusableInput) {
  EXPECT_THROW(line_interaction({0.1, 0.2}, {0, 1, 0, 0}), std::invalid_argument);
  EXPECT_THROW(line_interaction({NAN, 0.2}, {0, 1, 0, -1}), std::invalid_argument);
  const robot::Geometry g = robot::load_preset("hibre2bis");
  EXPECT_THROW(project_floor_line(g, 0, {1, 1}, {0, 0}), std::invalid_argument);
}

TEST(LineInteraction, NearestRepresentative) {
  const ImageLine r = same_line_nearest({0.2, 3.0}, {-0.1, -0.2});
  EXPECT_NEAR(r.rho, -0.2, 1e-15);
  EXPECT_NEAR(r.theta, 3.0 - M_PI, 1e-15);
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
}

}  // namespace
}  // namespace hibre::servo
