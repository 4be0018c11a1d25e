// State integration against an independent fine-step integration of eq. 13,
// closed-form special cases, slip, encoders, pan limits.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "world/integrate.hpp"

namespace hibre::world {
namespace {

robot::Geometry geometry() {
  robot::Geometry g;
  g.wheel_radius = 0.1;
  g.half_axle = 0.25;
  g.pan_min = -2;
  g.pan_max = 2;
  return g;
}

// Independent oracle: RK4 on eq. 13 with tiny steps.
State rk4(const robot::Geometry& g, State s, const robot::WheelCommand& q, double dt, int steps) {
  const robot::BaseTwist t = robot::to_twist(g, q);
  auto f = [&](double theta) { return Eigen::Vector3d(t.v * std::cos(theta), t.v * std::sin(theta), t.omega); };
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3d k1 = f(s.theta), k2 = f(s.theta + h / 2 * k1[2]), k3 = f(s.theta + h / 2 * k2[2]),
                          k4 = f(s.theta + h * k3[2]);
    const Eigen::Vector3d d = h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    s.x += d[0];
    s.y += d[1];
    s.theta += d[2];
  }
  return s;
}

double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

TEST(WorldIntegrate, ExactArcMatchesFineNumericalIntegration) {
  const robot::Geometry g = geometry();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const State s0{u(rng), u(rng), M_PI * u(rng), 0, 0, 0};
    const robot::WheelCommand q{5 * u(rng), 5 * u(rng), 0};
    const double dt = 0.5 + u(rng) * 0.4;
    const State got = integrate(g, s0, q, dt);
    const State want = rk4(g, s0, q, dt, 20000);
    EXPECT_NEAR(got.x, want.x, 1e-9);
    EXPECT_NEAR(got.y, want.y, 1e-9);
    EXPECT_LT(angle_diff(got.theta, want.theta), 1e-9);
  }
}

TEST(WorldIntegrate, ClosedFormCases) {
  const robot::Geometry g = geometry();
  // Straight: both wheels at 2 rad/s, 0.2 m/s for 3 s along 30 degrees.
  State s = integrate(g, {1, 2, M_PI / 6}, {2, 2, 0}, 3);
  EXPECT_NEAR(s.x, 1 + 0.6 * std::cos(M_PI / 6), 1e-12);
  EXPECT_NEAR(s.y, 2 + 0.6 * std::sin(M_PI / 6), 1e-12);
  // Spin in place: omega = r / (2 DY) (q_ri - q_le) = 0.2 * 2 = 0.4 rad/s, half a turn.
  s = integrate(g, {1, 2, 0}, {1, -1, 0}, M_PI / 0.4);
  EXPECT_NEAR(s.x, 1, 1e-12);
  EXPECT_NEAR(s.y, 2, 1e-12);
  EXPECT_LT(angle_diff(s.theta, M_PI), 1e-12);
  // Quarter circle of radius R = v / omega: right wheel 3, left 1 -> v = 0.2, omega = 0.4, R = 0.5.
  s = integrate(g, {0, 0, 0}, {3, 1, 0}, (M_PI / 2) / 0.4);
  EXPECT_NEAR(s.x, 0.5, 1e-12);
  EXPECT_NEAR(s.y, 0.5, 1e-12);
  EXPECT_LT(angle_diff(s.theta, M_PI / 2), 1e-12);
}

TEST(WorldIntegrate, ManySmallStepsEqualOneLargeStep) {
  const robot::Geometry g = geometry();
  const robot::WheelCommand q{4, 1.5, 0.3};
  State a{0.3, -0.2, 0.7, 0, 0, 0};
  for (int i = 0; i < 1000; ++i) a = integrate(g, a, q, 0.001);
  const State b = integrate(g, {0.3, -0.2, 0.7, 0, 0, 0}, q, 1.0);
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_LT(angle_diff(a.theta, b.theta), 1e-12);
  EXPECT_NEAR(a.pan, 0.3, 1e-12);
  EXPECT_NEAR(a.wheel_ri, 4, 1e-9);
  EXPECT_NEAR(a.wheel_le, 1.5, 1e-9);
}

TEST(WorldIntegrate, SlipScalesGroundSpeedNotEncoders) {
  const robot::Geometry g = geometry();
  const State s = integrate(g, {}, {2, 2, 0}, 1.0, Slip{0.5, 0.5});
  EXPECT_NEAR(s.x, 0.1, 1e-12);  // half of 0.2 m
  EXPECT_NEAR(s.wheel_ri, 2, 1e-12);
  EXPECT_NEAR(s.wheel_le, 2, 1e-12);
  // Slip on one wheel only turns the robot: right at 1.0, left at 0.5 of 2 rad/s.
  const State t = integrate(g, {}, {2, 2, 0}, 1.0, Slip{1.0, 0.5});
  EXPECT_GT(t.theta, 0);
  EXPECT_NEAR(t.theta, 0.1 / 0.5 * 1.0, 1e-12);  // omega = r (2 - 1) / (2 DY)
}

TEST(WorldIntegrate, PanStopsAtLimitsAndThetaWraps) {
  const robot::Geometry g = geometry();
  EXPECT_DOUBLE_EQ(integrate(g, {0, 0, 0, 1.5}, {0, 0, 1}, 1.0).pan, 2.0);
  EXPECT_DOUBLE_EQ(integrate(g, {0, 0, 0, -1.5}, {0, 0, -1}, 1.0).pan, -2.0);
  const State s = integrate(g, {0, 0, 3.0}, {1, -1, 0}, 1.0);  // +0.4 rad past pi
  EXPECT_NEAR(s.theta, 3.4 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(M_PI), M_PI, 1e-15);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-15);
}

TEST(WorldIntegrate, RejectsBadInput) {
  const robot::Geometry g = geometry();
  EXPECT_THROW(integrate(g, {}, {1, 1, 0}, -0.1), std::invalid_argument);
  EXPECT_THROW(integrate(g, {}, {1, 1, 0}, NAN), std::invalid_argument);
  EXPECT_THROW(integrate(g, {}, {NAN, 1, 0}, 0.1), std::invalid_argument);
  EXPECT_THROW(integrate(g, {}, {1, 1, INFINITY}, 0.1), std::invalid_argument);
  EXPECT_THROW(SlipModel(1, -0.1, 1), std::invalid_argument);
}

TEST(WorldSlipModel, SeededAndDistributed) {
  SlipModel a(0.95, 0.02, 7), b(0.95, 0.02, 7), c(0.95, 0.02, 8);
  double sum = 0, sum2 = 0;
  bool differs = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Slip sa = a.draw(), sb = b.draw(), sc = c.draw();
    EXPECT_EQ(sa.right, sb.right);
    EXPECT_EQ(sa.left, sb.left);
    differs |= sa.right != sc.right;
    sum += sa.right;
    sum2 += sa.right * sa.right;
  }
  EXPECT_TRUE(differs);
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.95, 0.001);
  EXPECT_NEAR(std, 0.02, 0.001);
}

}  // namespace
}  // namespace hibre::world
