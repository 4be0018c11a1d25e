// The mu-blend (eq. 11-12): mu's limits, values and monotonicity, the blend,
// and the identity behind PanSource::compensation.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "eq15.hpp"
#include "pancomp/mu_blend.hpp"
#include "pancomp/pan_compensation.hpp"
#include "servo/servo_law.hpp"

namespace hibre::pancomp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PancompMu, LimitsAndValues) {
  const MuParameters p{0.1, 0.05, 0.95};
  EXPECT_DOUBLE_EQ(blend_weight(0.0, p), 0.05);  // eq. 12 gives 0: clamped to mu_min
  EXPECT_DOUBLE_EQ(blend_weight(1e-4, p), 0.05);
  EXPECT_NEAR(blend_weight(0.1, p), 1 - std::exp(-1.0), 1e-15);  // 0.63 at one scale
  EXPECT_NEAR(blend_weight(0.05, p), 1 - std::exp(-0.5), 1e-15);
  EXPECT_DOUBLE_EQ(blend_weight(10.0, p), 0.95);  // eq. 12 tends to 1: clamped to mu_max
}

TEST(PancompMu, NonDecreasingAndStrictlyInside) {
  const MuParameters p{0.08, 0.1, 0.9};
  double previous = 0;
  bool rose = false;
  for (double d = 0; d < 1.0; d += 1e-3) {
    const double mu = blend_weight(d, p);
    EXPECT_GE(mu, previous);
    EXPECT_GT(mu, 0);
    EXPECT_LT(mu, 1);
    rose = rose || mu > previous + 1e-6;
    previous = mu;
  }
  EXPECT_TRUE(rose);
}

TEST(PancompMu, FromFeaturesUsesTheCentroidErrorNorm) {
  const MuParameters p{0.1, 0.01, 0.99};
  Eigen::VectorXd s_star(8);
  s_star << -0.1, -0.1, 0.1, -0.1, 0.1, 0.1, -0.1, 0.1;
  EXPECT_LT(feature_centroid(s_star).norm(), 1e-17);
  // The target shifted by (0.03, -0.04): centroid error 0.05 whatever the shape.
  Eigen::VectorXd s = s_star;
  for (int i = 0; i < 4; ++i) s.segment<2>(2 * i) += Eigen::Vector2d(0.03, -0.04);
  s(0) += 0.02, s(2) -= 0.02;  // a deformation that leaves the centroid
  EXPECT_NEAR(blend_weight(s, s_star, p), 1 - std::exp(-0.5), 1e-12);
  // Only the distance counts, not its direction.
  Eigen::VectorXd s_rotated = s_star;
  for (int i = 0; i < 4; ++i) s_rotated.segment<2>(2 * i) += Eigen::Vector2d(-0.05, 0.0);
  EXPECT_NEAR(blend_weight(s_rotated, s_star, p), blend_weight(s, s_star, p), 1e-12);
}

TEST(PancompMu, RejectsBadParametersAndInput) {
  EXPECT_THROW(validate(MuParameters{0.0, 0.1, 0.9}), std::invalid_argument);
  EXPECT_THROW(validate(MuParameters{-1, 0.1, 0.9}), std::invalid_argument);
  EXPECT_THROW(validate(MuParameters{kNaN, 0.1, 0.9}), std::invalid_argument);
  EXPECT_THROW(validate(MuParameters{0.1, 0.0, 0.9}), std::invalid_argument);
  EXPECT_THROW(validate(MuParameters{0.1, 0.1, 1.0}), std::invalid_argument);
  EXPECT_THROW(validate(MuParameters{0.1, 0.6, 0.5}), std::invalid_argument);
  EXPECT_THROW(validate(MuParameters{0.1, kNaN, 0.5}), std::invalid_argument);
  EXPECT_NO_THROW(validate(MuParameters{0.1, 0.5, 0.5}));
  const MuParameters p;
  EXPECT_THROW(blend_weight(-0.1, p), std::invalid_argument);
  EXPECT_THROW(blend_weight(kNaN, p), std::invalid_argument);
  EXPECT_THROW(blend_weight(std::numeric_limits<double>::infinity(), p), std::invalid_argument);
  EXPECT_THROW(blend_weight(Eigen::VectorXd::Zero(8), Eigen::VectorXd::Zero(6), p),
               std::invalid_argument);
  EXPECT_THROW(feature_centroid(Eigen::VectorXd::Zero(5)), std::invalid_argument);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(8);
  s(3) = kNaN;
  EXPECT_THROW(feature_centroid(s), std::invalid_argument);
}

TEST(PancompBlend, IsEquation11WithThePanFromTheChosenSource) {
  const Eigen::Vector3d q_vs(1.0, 2.0, 0.3), q_rep(-1.0, 0.5, -0.2);
  const Eigen::VectorXd q = blend(0.25, q_vs, q_rep);
  EXPECT_NEAR(q(0), 0.25 * 1.0 + 0.75 * -1.0, 1e-15);
  EXPECT_NEAR(q(1), 0.25 * 2.0 + 0.75 * 0.5, 1e-15);
  EXPECT_NEAR(q(2), 0.25 * 0.3 + 0.75 * -0.2, 1e-15);
  const Eigen::VectorXd q_servo_pan = blend(0.25, q_vs, q_rep, PanSource::servo);
  EXPECT_EQ(q_servo_pan.head<2>(), q.head<2>());
  EXPECT_EQ(q_servo_pan(2), 0.3);
}

TEST(PancompBlend, RejectsBadInput) {
  const Eigen::Vector3d q(1, 2, 3);
  for (double mu : {0.0, 1.0, -0.1, 1.5, kNaN}) {
    EXPECT_THROW(blend(mu, q, q), std::invalid_argument) << mu;
  }
  EXPECT_THROW(blend(0.5, q, Eigen::Vector2d(1, 2)), std::invalid_argument);
  EXPECT_THROW(blend(0.5, Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1)),
               std::invalid_argument);
  EXPECT_THROW(blend(0.5, q, Eigen::Vector3d(1, kNaN, 3)), std::invalid_argument);
}

TEST(PancompBlend, CompensationPanIsEq10ForTheBlendedWheels) {
  // mu q_vs_pan + (1 - mu) q_rep_pan, with q_rep_pan from eq. 10, is the pan
  // eq. 10 gives for the blended wheel velocities: the pan does the servo's
  // work given the base's actual command.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  test::Hibre2BisGeometry g;
  for (int k = 0; k < 50; ++k) {
    servo::ServoInput in;
    in.s.resize(8);
    in.s_star.resize(8);
    for (int i = 0; i < 8; ++i) in.s(i) = 0.4 * u(rng), in.s_star(i) = 0.4 * u(rng);
    in.depth = Eigen::VectorXd::Constant(4, 2.0 + u(rng));
    in.depth_star = Eigen::VectorXd::Constant(4, 1.2);
    in.jacobian = test::eq15_visp_axes(g, 0.8 * u(rng), true);
    servo::ServoOptions o;
    o.depth = servo::DepthChoice::mean;
    o.gain.u = servo::GainSchedule::exponential(1.0, 4.0, 0.3);
    o.gain.v = servo::GainSchedule::linear(2.0, 0.5, 0.3);
    const servo::ServoOutput vs = servo::compute_servo_law(in, o);
    ASSERT_EQ(vs.status, servo::ServoStatus::ok);
    const Eigen::VectorXd lambda_e = vs.lambda.cwiseProduct(vs.error);

    const Eigen::Vector2d wheels_rep(3 * u(rng), 3 * u(rng));
    const PanCompensation rep = compensate_pan(vs.interaction, in.jacobian, lambda_e, wheels_rep);
    const Eigen::Vector3d q_rep(wheels_rep(0), wheels_rep(1), rep.q_pan);
    const double mu = 0.05 + 0.9 * std::abs(u(rng));
    const Eigen::VectorXd q = blend(mu, vs.q_dot, q_rep);

    const PanCompensation actual =
        compensate_pan(vs.interaction, in.jacobian, lambda_e, q.head<2>());
    EXPECT_NEAR(q(2), actual.q_pan, 1e-9 * std::max(1.0, std::abs(q(2))));
  }
}

}  // namespace
}  // namespace hibre::pancomp
