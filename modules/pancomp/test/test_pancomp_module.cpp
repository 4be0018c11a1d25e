// The pancomp module through the runtime on memq://: q^rep against the core
// (eq. 10 at the fed features and pan), the image held still to first order
// under the base's repulsive motion plus the compensation, the fallback to
// eq. 18 without features, and Lambda e from the servo's poster.
#include <gtest/gtest.h>

#include <cmath>

#include <hibre/avoid_state_t.hpp>
#include <hibre/features_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/servo_state_t.hpp>

#include "pancomp/pan_compensation.hpp"
#include "pancomp/pancomp_module.hpp"
#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "runtime/testing/rig.hpp"
#include "servo/interaction.hpp"

namespace hibre::pancomp {
namespace {

using S = rt::Reply::Status;

// The 0.2 m square 1 m ahead, a little left and up: s in normalized coordinates.
const double kPoints[4][2] = {{-0.15, -0.12}, {0.05, -0.12}, {0.05, 0.08}, {-0.15, 0.08}};

struct PancompRig : rt::testing::Rig {
  PancompRig() : Rig(make_spec()) {}
  rt::testing::Record<hibre::qrep_t> out = record_poster<hibre::qrep_t>("qrep");

  void features(bool valid = true) {
    hibre::features_t f{};
    f.header.utime = utime;
    f.state = valid ? "tracking" : "lost";
    f.valid = valid;
    f.n_points = 4;
    for (const auto& p : kPoints) {
      hibre::feature_point_t q{};
      q.x = p[0];
      q.y = p[1];
      q.valid = valid;
      f.points.push_back(q);
    }
    feed("features", f);
  }
  void pan(double pan) {
    hibre::odometry_t o{};
    o.pan = pan;
    feed("odometry", o);
  }
  void avoid(double q_ri, double q_le, bool active = true) {
    hibre::avoid_state_t a{};
    a.active = active;
    a.q_rep[0] = q_ri;
    a.q_rep[1] = q_le;
    feed("avoid", a);
    periods(1);
  }
};

Eigen::VectorXd s_vector() {
  Eigen::VectorXd s(8);
  for (int i = 0; i < 4; ++i) s.segment<2>(2 * i) << kPoints[i][0], kPoints[i][1];
  return s;
}

TEST(PancompModule, QRepIsEq10AtTheFedFeaturesAndHoldsTheImage) {
  PancompRig rig;
  rig.pan(0.3);
  rig.features();
  rig.avoid(1.5, 0.4);  // AVOID turning the base right while moving forward
  ASSERT_EQ(rig.out->size(), 1u);
  const hibre::qrep_t& q = rig.out->back();
  EXPECT_TRUE(q.active);
  EXPECT_EQ(q.pan_law, "cancel");
  EXPECT_EQ(q.pan_used, "cancel");
  EXPECT_EQ(q.q_rep[0], 1.5);
  EXPECT_EQ(q.q_rep[1], 0.4);
  // The core, by hand, at depth 1 m (the parameter's default).
  const robot::Geometry g = robot::load_robot("hibre2bis");
  const InteractionMatrix L = servo::points_interaction(s_vector(), Eigen::VectorXd::Constant(4, 1.0));
  const RobotJacobian J = robot::camera_jacobian(g, 0.3);
  const PanCompensation want = compensate_pan(L, J, Eigen::VectorXd::Zero(8), Eigen::Vector2d(1.5, 0.4));
  EXPECT_NEAR(q.q_rep[2], want.q_pan, 1e-12);
  // First order: s_dot = L J q. The compensation must remove most of the
  // image motion that the base's repulsive motion alone would cause.
  const Eigen::VectorXd alone = L * J * Eigen::Vector3d(1.5, 0.4, 0);
  const Eigen::VectorXd with = L * J * Eigen::Vector3d(q.q_rep[0], q.q_rep[1], q.q_rep[2]);
  EXPECT_LT(with.norm(), 0.25 * alone.norm()) << "alone " << alone.norm() << ", compensated " << with.norm();
  EXPECT_NEAR(q.residual_norm, with.norm(), 1e-9);
}

TEST(PancompModule, WithoutFeaturesThePanHoldsTheCameraHeading) {
  PancompRig rig;
  rig.pan(0);
  rig.features(false);  // the target is lost
  rig.avoid(1.0, -1.0);
  ASSERT_EQ(rig.out->size(), 1u);
  const robot::Geometry g = robot::load_robot("hibre2bis");
  EXPECT_EQ(rig.out->back().pan_used, "rotation");
  EXPECT_NEAR(rig.out->back().q_rep[2], pan_rate_cancelling_base_rotation(1.0, -1.0, g.wheel_radius, g.half_axle),
              1e-12);
  EXPECT_EQ(rig.out->back().features_utime, 0);
}

TEST(PancompModule, DecoupledTakesLambdaEFromTheServo) {
  PancompRig rig;
  ASSERT_EQ(rig.set("pan_law", "\"decoupled\"").status, S::Done);
  rig.pan(0);
  rig.features();
  hibre::servo_state_t sv{};
  sv.state = "servoing";
  sv.n_points = 4;
  sv.n_features = 8;
  sv.s_px.assign(4, std::vector<double>(2, 0.0));
  sv.s_star_px.assign(4, std::vector<double>(2, 0.0));
  sv.depth_used.assign(4, 2.0);
  sv.e.assign(8, 0.05);
  sv.lambdas.assign(8, 0.5);
  rig.feed("servo", sv);
  rig.avoid(0.5, 0.5);
  ASSERT_EQ(rig.out->size(), 1u);
  const robot::Geometry g = robot::load_robot("hibre2bis");
  const InteractionMatrix L = servo::points_interaction(s_vector(), Eigen::VectorXd::Constant(4, 2.0));
  const PanCompensation want = compensate_pan(L, robot::camera_jacobian(g, 0), Eigen::VectorXd::Constant(8, 0.025),
                                              Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(rig.out->back().pan_used, "decoupled");
  EXPECT_NEAR(rig.out->back().q_rep[2], want.q_pan, 1e-12);
}

TEST(PancompModule, PanGainGivesThePanALambdaOfItsOwn) {
  // The servo's Lambda is small at a large error (eq. 5); pan_gain replaces
  // it on every component: Lambda e = pan_gain e.
  PancompRig rig;
  ASSERT_EQ(rig.set("pan_law", "\"decoupled\"").status, S::Done);
  ASSERT_EQ(rig.set("pan_gain", "2.0").status, S::Done);
  rig.pan(0);
  rig.features();
  hibre::servo_state_t sv{};
  sv.state = "servoing";
  sv.n_points = 4;
  sv.n_features = 8;
  sv.s_px.assign(4, std::vector<double>(2, 0.0));
  sv.s_star_px.assign(4, std::vector<double>(2, 0.0));
  sv.depth_used.assign(4, 2.0);
  sv.e.assign(8, 0.05);
  sv.lambdas.assign(8, 0.5);
  rig.feed("servo", sv);
  rig.avoid(0.5, 0.5);
  ASSERT_EQ(rig.out->size(), 1u);
  const robot::Geometry g = robot::load_robot("hibre2bis");
  const InteractionMatrix L = servo::points_interaction(s_vector(), Eigen::VectorXd::Constant(4, 2.0));
  const PanCompensation want = compensate_pan(L, robot::camera_jacobian(g, 0), Eigen::VectorXd::Constant(8, 0.1),
                                              Eigen::Vector2d(0.5, 0.5));
  EXPECT_NEAR(rig.out->back().q_rep[2], want.q_pan, 1e-12);
  EXPECT_EQ(rig.set("pan_gain", "-1").status, S::Error);
}

TEST(PancompModule, ABadPanLawIsRefusedAndANaNIsReportedNotCrashed) {
  PancompRig rig;
  EXPECT_EQ(rig.set("pan_law", "\"eq17\"").status, S::Error);
  rig.pan(0);
  rig.avoid(std::nan(""), 0);
  ASSERT_EQ(rig.out->size(), 1u);
  EXPECT_FALSE(rig.out->back().active);
  EXPECT_NE(rig.out->back().status.find("refused"), std::string::npos);
  rig.avoid(0.2, 0.1);
  EXPECT_EQ(rig.out->back().status, "ok");
}

}  // namespace
}  // namespace hibre::pancomp
