// The limiter's arithmetic: speed and acceleration limits that keep the
// curvature, pan rate and angle limits, the watchdog, limit validation.
#include "base/limiter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robot/geometry_yaml.hpp"

namespace hibre::base {
namespace {

const Limits kLimits{6.0, 10.0, 1.2, -2.6, 2.6};
constexpr double kDt = 0.01;

// Curvature of the path of a differential base, up to the constant 1/DY.
double curvature(const robot::WheelCommand& q) { return (q.q_ri - q.q_le) / (q.q_ri + q.q_le); }

TEST(Limiter, SpeedLimitScalesBothWheelsAndKeepsTheCurvature) {
  const robot::WheelCommand fast{12, 6, 0.3};
  const auto q = clamp_wheel_speed(fast, 6);
  EXPECT_DOUBLE_EQ(q.q_ri, 6);
  EXPECT_DOUBLE_EQ(q.q_le, 3);
  EXPECT_DOUBLE_EQ(q.q_pl, 0.3);
  EXPECT_DOUBLE_EQ(curvature(q), curvature(fast));
  // The faster wheel is the one that is limited, whatever its sign.
  const auto back = clamp_wheel_speed({-3, -9, 0}, 6);
  EXPECT_DOUBLE_EQ(back.q_le, -6);
  EXPECT_DOUBLE_EQ(back.q_ri, -2);
  // Within the limit: unchanged.
  const auto slow = clamp_wheel_speed({5, -6, 0}, 6);
  EXPECT_EQ(slow.q_ri, 5);
  EXPECT_EQ(slow.q_le, -6);
}

TEST(Limiter, AccelerationRampFromRestKeepsTheCurvatureAndTheRate) {
  Limiter lim(kLimits);
  const robot::WheelCommand wanted{6, 3, 0};
  const double max_step = kLimits.wheel_accel_max * kDt;
  robot::WheelCommand prev{};
  int periods = 0;
  while (!(lim.last().q_ri == 6 && lim.last().q_le == 3)) {
    const auto q = lim.step(wanted, 0.0, kDt);
    ++periods;
    ASSERT_LE(std::abs(q.q_ri - prev.q_ri), max_step * (1 + 1e-12));
    ASSERT_LE(std::abs(q.q_le - prev.q_le), max_step * (1 + 1e-12));
    ASSERT_NEAR(curvature(q), curvature(wanted), 1e-12) << "period " << periods;
    prev = q;
    ASSERT_LT(periods, 1000);
  }
  // The faster wheel sets the pace: 6 rad/s at 10 rad/s^2 is 0.6 s.
  EXPECT_EQ(periods, 60);
}

TEST(Limiter, ATriggeredStepAcceleratesForTheTimeSinceTheLastOne) {
  // A step that a command triggered 2 ms after the last one may change the
  // wheels by 2 ms of acceleration, not a period's: the ramp takes as long
  // in time however often it is stepped.
  Limiter lim(kLimits);
  const double since = 0.002;
  const auto q = lim.step({6, 3, 0}, 0.0, kDt, since);
  EXPECT_NEAR(q.q_ri, kLimits.wheel_accel_max * since, 1e-12);
  EXPECT_NEAR(curvature(q), 1.0 / 3.0, 1e-12);  // (6 - 3) / (6 + 3): the arc is kept
  int steps = 1;
  while (!(lim.last().q_ri == 6 && lim.last().q_le == 3) && steps < 10000) {
    lim.step({6, 3, 0}, 0.0, kDt, since);
    ++steps;
  }
  EXPECT_NEAR(steps, 300, 1);  // 0.6 s, as in periods of 10 ms
  // A time since the last step that is not finite and > 0 is refused.
  EXPECT_THROW(lim.step({6, 3, 0}, 0.0, kDt, 0.0), std::invalid_argument);
  EXPECT_THROW(lim.step({6, 3, 0}, 0.0, kDt, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Limiter, StoppingRampsDownAlongTheCurrentArcAndEndsAtExactlyZero) {
  Limiter lim(kLimits);
  for (int i = 0; i < 100; ++i) lim.step({4, -2, 0}, 0.0, kDt);  // spinning on a tight arc
  ASSERT_EQ(lim.last().q_ri, 4);
  int periods = 0;
  while (!lim.at_rest()) {
    const auto q = lim.step({}, 0.0, kDt);
    ++periods;
    if (!lim.at_rest()) {
      ASSERT_NEAR(curvature(q), curvature({4, -2, 0}), 1e-12) << "no swerve while stopping";
    }
    ASSERT_LT(periods, 1000);
  }
  EXPECT_EQ(periods, 40);  // 4 rad/s at 10 rad/s^2
}

TEST(Limiter, ResetIsAnImmediateStop) {
  Limiter lim(kLimits);
  for (int i = 0; i < 100; ++i) lim.step({5, 5, 0}, 0.0, kDt);
  lim.reset();
  EXPECT_TRUE(lim.at_rest());
  // And the next command ramps up from rest.
  EXPECT_NEAR(lim.step({5, 5, 0}, 0.0, kDt).q_ri, 0.1, 1e-12);
}

TEST(Limiter, LoweredSpeedLimitCapsTheCommandAtOnce) {
  Limiter lim(kLimits);
  for (int i = 0; i < 100; ++i) lim.step({6, 4, 0}, 0.0, kDt);
  Limits slower = kLimits;
  slower.wheel_speed_max = 3;
  lim.set_limits(slower);
  const auto q = lim.step({6, 4, 0}, 0.0, kDt);
  EXPECT_DOUBLE_EQ(q.q_ri, 3);
  EXPECT_DOUBLE_EQ(q.q_le, 2);
}

TEST(Limiter, ANonFiniteCommandIsTakenAsAStop) {
  Limiter lim(kLimits);
  for (int i = 0; i < 100; ++i) lim.step({2, 2, 0.5}, 0.0, kDt);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto q = lim.step({nan, 2, 0}, 0.0, kDt);
  EXPECT_NEAR(q.q_ri, 1.9, 1e-12);  // ramping down, not NaN
  EXPECT_NEAR(q.q_le, 1.9, 1e-12);
  EXPECT_EQ(q.q_pl, 0);
  EXPECT_THROW(lim.step({}, 0.0, 0.0), std::invalid_argument);
}

TEST(Limiter, PanRateIsClampedToItsLimit) {
  EXPECT_DOUBLE_EQ(limit_pan_rate(5, 0, kLimits, kDt), 1.2);
  EXPECT_DOUBLE_EQ(limit_pan_rate(-5, 0, kLimits, kDt), -1.2);
  EXPECT_DOUBLE_EQ(limit_pan_rate(0.7, 0, kLimits, kDt), 0.7);
}

TEST(Limiter, PanNeverMovesPastItsAngleLimits) {
  // Pan toward pan_max at full rate, integrating as the joint would.
  Limiter lim(kLimits);
  double pan = 2.0;
  for (int i = 0; i < 200; ++i) {
    pan += lim.step({0, 0, 1.2}, pan, kDt).q_pl * kDt;
    ASSERT_LE(pan, kLimits.pan_max + 1e-12);
  }
  EXPECT_NEAR(pan, kLimits.pan_max, 1e-12);  // it reaches the limit and stays there
  // At the limit: no motion past it, motion back allowed.
  EXPECT_EQ(limit_pan_rate(1.0, kLimits.pan_max, kLimits, kDt), 0);
  EXPECT_EQ(limit_pan_rate(-1.0, kLimits.pan_max, kLimits, kDt), -1.0);
  // Beyond a limit (e.g. moved by hand): no further out, and no push either; back is allowed.
  EXPECT_EQ(limit_pan_rate(1.0, 2.8, kLimits, kDt), 0);
  EXPECT_EQ(limit_pan_rate(0.0, 2.8, kLimits, kDt), 0);
  EXPECT_EQ(limit_pan_rate(-1.0, 2.8, kLimits, kDt), -1.0);
  EXPECT_EQ(limit_pan_rate(-1.0, -2.9, kLimits, kDt), 0);
  // Near the lower limit the rate brings it exactly to the limit in one period.
  EXPECT_NEAR(-2.55 + limit_pan_rate(-1.2, -2.55, kLimits, kDt) * kDt, -2.562, 1e-12);  // not yet
  EXPECT_NEAR(-2.595 + limit_pan_rate(-1.2, -2.595, kLimits, kDt) * kDt, -2.6, 1e-12);
}

TEST(Limiter, PanDoesNotMoveWhileItsAngleIsUnknown) {
  Limiter lim(kLimits);
  EXPECT_EQ(lim.step({1, 1, 1.0}, std::nullopt, kDt).q_pl, 0);
  EXPECT_EQ(lim.step({1, 1, 1.0}, std::numeric_limits<double>::quiet_NaN(), kDt).q_pl, 0);
  EXPECT_EQ(lim.step({1, 1, 1.0}, 0.0, kDt).q_pl, 1.0);
}

TEST(Limiter, WatchdogIsAFunctionOfTheCommandsAge) {
  EXPECT_TRUE(command_is_fresh(0, 0.1));
  EXPECT_TRUE(command_is_fresh(0.099, 0.1));
  EXPECT_FALSE(command_is_fresh(100000 * 1e-6, 0.1));  // exactly 100 ms, from microseconds
  EXPECT_FALSE(command_is_fresh(0.5, 0.1));
  EXPECT_FALSE(command_is_fresh(-0.001, 0.1));  // from the future: a clock went back
}

TEST(Limiter, LimitsAreCheckedAgainstTheRobotsPhysicalOnes) {
  const Limits phys = limits_of(robot::load_preset("hibre2bis"));
  EXPECT_EQ(phys.wheel_speed_max, 6.0);
  EXPECT_EQ(phys.pan_max, 2.6);
  EXPECT_FALSE(check_within(phys, phys));
  Limits l = phys;
  l.wheel_speed_max = 3;
  EXPECT_FALSE(check_within(l, phys));
  l.wheel_speed_max = 7;
  auto why = check_within(l, phys);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("max_wheel_speed"), std::string::npos) << *why;
  EXPECT_NE(why->find("physical"), std::string::npos) << *why;
  l = phys;
  l.wheel_accel_max = -1;
  EXPECT_NE(check_within(l, phys).value_or("").find("max_wheel_accel"), std::string::npos);
  l = phys;
  l.pan_rate_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(check_within(l, phys).value_or("").find("max_pan_rate"), std::string::npos);
  l = phys;
  l.pan_rate_max = 0;
  EXPECT_TRUE(check_within(l, phys));
}

TEST(Limiter, UnusableLimitsAreRefusedWithTheFieldName) {
  Limits l = kLimits;
  l.pan_min = 3;
  try {
    Limiter lim(l);
    FAIL() << "pan_min > pan_max accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pan_max"), std::string::npos) << e.what();
  }
  l = kLimits;
  l.wheel_speed_max = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(l), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::base
