// Odometry from wheel angles against closed-form arcs, a square path, and an
// independent fine integration of eq. 13.
#include "base/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robot/geometry_yaml.hpp"

namespace hibre::base {
namespace {

const robot::Geometry kRobot = robot::load_preset("hibre2bis");  // r = 0.1, DY = 0.25

// The circle of constant wheel speeds, in closed form: radius R = v / w,
// starting at the origin facing +x.
robot::BasePose circle(double v, double w, double t) {
  const double R = v / w;
  return {R * std::sin(w * t), R * (1 - std::cos(w * t)), wrap_angle(w * t)};
}

TEST(Odometry, OneReadingAfterAWholeArcIsExact) {
  Odometry odo(kRobot);
  const double q_ri = 3.0, q_le = 1.0, t = 2.5;  // a long arc, more than a quarter turn
  const robot::BaseTwist tw = robot::to_twist(kRobot, {q_ri, q_le, 0});
  odo.update(0, 0);
  odo.update(q_ri * t, q_le * t);
  const robot::BasePose want = circle(tw.v, tw.omega, t);
  EXPECT_NEAR(odo.pose().x, want.x, 1e-12);
  EXPECT_NEAR(odo.pose().y, want.y, 1e-12);
  EXPECT_NEAR(odo.pose().theta, want.theta, 1e-12);
  EXPECT_NEAR(odo.distance(), tw.v * t, 1e-12);
}

TEST(Odometry, ManySmallIncrementsFollowTheSameCircle) {
  Odometry odo(kRobot);
  const double q_ri = -1.0, q_le = 2.0;  // backward-ish while turning right
  const robot::BaseTwist tw = robot::to_twist(kRobot, {q_ri, q_le, 0});
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 0.01;
    odo.update(q_ri * t, q_le * t);
    if (k % 100 == 0) {
      const robot::BasePose want = circle(tw.v, tw.omega, t);
      ASSERT_NEAR(odo.pose().x, want.x, 1e-10) << "t = " << t;
      ASSERT_NEAR(odo.pose().y, want.y, 1e-10) << "t = " << t;
      ASSERT_NEAR(std::remainder(odo.pose().theta - want.theta, 2 * M_PI), 0, 1e-10) << "t = " << t;
    }
  }
}

TEST(Odometry, StraightLinesAndTurnsOnTheSpotCloseASquare) {
  Odometry odo(kRobot);
  const double r = kRobot.wheel_radius, dy = kRobot.half_axle;
  double right = 10.0, left = -4.0;  // encoders need not start at 0
  odo.update(right, left);
  const double side = 1.0 / r;                  // wheel angle for 1 m
  const double quarter = (M_PI / 2) * dy / r;   // each wheel's angle for a quarter turn
  const robot::BasePose corners[] = {{1, 0, M_PI / 2}, {1, 1, M_PI}, {0, 1, -M_PI / 2}, {0, 0, 0}};
  for (const auto& c : corners) {
    for (int i = 0; i < 10; ++i) odo.update(right += side / 10, left += side / 10);
    for (int i = 0; i < 7; ++i) odo.update(right += quarter / 7, left -= quarter / 7);
    EXPECT_NEAR(odo.pose().x, c.x, 1e-12);
    EXPECT_NEAR(odo.pose().y, c.y, 1e-12);
    EXPECT_NEAR(std::remainder(odo.pose().theta - c.theta, 2 * M_PI), 0, 1e-12);
  }
  EXPECT_NEAR(odo.distance(), 4.0, 1e-12);  // turns on the spot add no distance
}

// Eq. 13 integrated with RK4 on fine steps: an oracle that knows nothing of arcs.
robot::BasePose rk4(const robot::BasePose& p, const robot::WheelCommand& q, double dt) {
  auto f = [&](const robot::BasePose& s) {
    const Eigen::Vector4d d = robot::eq13_matrix(kRobot, s.theta) * Eigen::Vector3d(q.q_ri, q.q_le, q.q_pl);
    return d;
  };
  auto add = [](robot::BasePose s, const Eigen::Vector4d& d, double h) {
    return robot::BasePose{s.x + h * d(0), s.y + h * d(1), s.theta + h * d(2)};
  };
  const Eigen::Vector4d k1 = f(p), k2 = f(add(p, k1, dt / 2)), k3 = f(add(p, k2, dt / 2)),
                        k4 = f(add(p, k3, dt));
  return add(p, (k1 + 2 * k2 + 2 * k3 + k4) / 6, dt);
}

TEST(Odometry, AgreesWithAFineIntegrationOfEq13ForVaryingWheelSpeeds) {
  Odometry odo(kRobot);
  robot::BasePose truth;
  double right = 0, left = 0;
  odo.update(right, left);
  const double period = 0.01;
  for (int k = 0; k < 800; ++k) {
    // Wheel speeds that change every period (held within it, as the motors do).
    const double t = k * period;
    const robot::WheelCommand q{3 + 2 * std::sin(1.3 * t), 2 - 3 * std::cos(0.7 * t), 0};
    for (int s = 0; s < 20; ++s) truth = rk4(truth, q, period / 20);
    right += q.q_ri * period;
    left += q.q_le * period;
    odo.update(right, left);
  }
  EXPECT_NEAR(odo.pose().x, truth.x, 1e-9);
  EXPECT_NEAR(odo.pose().y, truth.y, 1e-9);
  EXPECT_NEAR(std::remainder(odo.pose().theta - truth.theta, 2 * M_PI), 0, 1e-9);
  EXPECT_GT(std::hypot(truth.x, truth.y), 1.0);  // it went somewhere
}

TEST(Odometry, FirstReadingIsTheReferenceAndBadReadingsAreIgnored) {
  Odometry odo(kRobot);
  EXPECT_FALSE(odo.has_reference());
  EXPECT_TRUE(odo.update(100, 100));
  EXPECT_EQ(odo.pose().x, 0);  // no jump from the encoders' initial values
  EXPECT_FALSE(odo.update(std::numeric_limits<double>::quiet_NaN(), 110));
  EXPECT_FALSE(odo.update(110, std::numeric_limits<double>::infinity()));
  EXPECT_TRUE(odo.update(110, 110));
  EXPECT_NEAR(odo.pose().x, 1.0, 1e-12);  // 10 rad of wheel at r = 0.1, from the last good reading
}

TEST(Odometry, ResetGoesBackToTheOriginAndKeepsCounting) {
  Odometry odo(kRobot);
  odo.update(0, 0);
  odo.update(5, 3);
  ASSERT_NE(odo.pose().x, 0);
  odo.reset();
  EXPECT_EQ(odo.pose().x, 0);
  EXPECT_EQ(odo.pose().theta, 0);
  odo.update(15, 13);
  EXPECT_NEAR(odo.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(odo.pose().y, 0, 1e-12);
}

TEST(Odometry, WrapAngleIsInMinusPiPi) {
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * M_PI / 2), M_PI / 2, 1e-15);
  EXPECT_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(20 * M_PI + 0.1), 0.1, 1e-12);
}

TEST(Odometry, RefusesAnUnusableGeometry) {
  robot::Geometry g = kRobot;
  g.half_axle = 0;
  EXPECT_THROW(Odometry{g}, robot::GeometryError);
}

}  // namespace
}  // namespace hibre::base
