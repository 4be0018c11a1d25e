// Gain schedules: analytic values, limits, bad parameters, and eq. 5 against
// ViSP's vpAdaptiveGain after mapping (beta, gamma, delta) <-> (l0, linf, l0').
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/vs/vpAdaptiveGain.h>

#include "servo/gain_schedule.hpp"

namespace hibre::servo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ServoGainSchedule, ConstantIsConstant) {
  const GainSchedule g = GainSchedule::constant(0.7);
  EXPECT_EQ(g.kind(), GainSchedule::Kind::constant);
  for (double x : {0.0, 0.01, 1.0, 100.0}) EXPECT_DOUBLE_EQ(g(x), 0.7);
}

TEST(ServoGainSchedule, LinearIsALineThenFlat) {
  const GainSchedule g = GainSchedule::linear(2.0, 0.5, 0.2);
  EXPECT_DOUBLE_EQ(g(0.0), 2.0);
  EXPECT_DOUBLE_EQ(g(0.1), 1.25);  // halfway along the line
  EXPECT_DOUBLE_EQ(g(0.2), 0.5);
  EXPECT_DOUBLE_EQ(g(0.3), 0.5);
  EXPECT_DOUBLE_EQ(g(1e6), 0.5);
  // Decreasing in |e| when lambda_zero > lambda_far, as the paper wants.
  double previous = g(0.0);
  for (double x = 0.005; x < 0.4; x += 0.005) {
    EXPECT_LE(g(x), previous);
    previous = g(x);
  }
  // An increasing line is allowed too, still clamped.
  const GainSchedule up = GainSchedule::linear(0.5, 2.0, 0.2);
  EXPECT_DOUBLE_EQ(up(0.1), 1.25);
  EXPECT_DOUBLE_EQ(up(5.0), 2.0);
}

TEST(ServoGainSchedule, ExponentialIsEquation5) {
  const double beta = 3.0, gamma = 12.0, delta = 0.3;
  const GainSchedule g = GainSchedule::exponential(beta, gamma, delta);
  for (double x : {0.0, 0.01, 0.05, 0.2, 1.0}) {
    EXPECT_NEAR(g(x), beta * std::exp(-gamma * x) + delta, 1e-15);
  }
  EXPECT_NEAR(g(0.0), beta + delta, 1e-15);
  EXPECT_NEAR(g(1e3), delta, 1e-15);
}

TEST(ServoGainSchedule, ExponentialMatchesVpAdaptiveGainAfterMapping) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.05, 5.0);
  for (int k = 0; k < 200; ++k) {
    const double beta = u(rng), gamma = 10 * u(rng), delta = u(rng);
    // eq. 5 -> vpAdaptiveGain: l0 = beta + delta, linf = delta, l0' = beta * gamma.
    const vpAdaptiveGain visp(beta + delta, delta, beta * gamma);
    const GainSchedule ours = GainSchedule::exponential(beta, gamma, delta);
    // vpAdaptiveGain -> eq. 5 through our mapping.
    const GainSchedule mapped = GainSchedule::from_adaptive_gain(beta + delta, delta, beta * gamma);
    const auto& p = std::get<GainSchedule::Exponential>(mapped.parameters());
    EXPECT_NEAR(p.beta, beta, 1e-12 * beta);
    EXPECT_NEAR(p.gamma, gamma, 1e-12 * gamma);
    EXPECT_NEAR(p.delta, delta, 1e-12 * delta);
    for (double x : {0.0, 1e-3, 0.02, 0.1, 0.5, 2.0}) {
      const double expected = visp.value_const(x);
      EXPECT_NEAR(ours(x), expected, 1e-12 * expected) << "x=" << x;
      EXPECT_NEAR(mapped(x), expected, 1e-12 * expected) << "x=" << x;
    }
  }
}

TEST(ServoGainSchedule, RejectsBadParameters) {
  for (double bad : {0.0, -1.0, kNaN, kInf}) {
    EXPECT_THROW(GainSchedule::constant(bad), std::invalid_argument);
    EXPECT_THROW(GainSchedule::linear(bad, 1, 1), std::invalid_argument);
    EXPECT_THROW(GainSchedule::linear(1, bad, 1), std::invalid_argument);
    EXPECT_THROW(GainSchedule::linear(1, 1, bad), std::invalid_argument);
    EXPECT_THROW(GainSchedule::exponential(bad, 1, 1), std::invalid_argument);
    EXPECT_THROW(GainSchedule::exponential(1, bad, 1), std::invalid_argument);
    EXPECT_THROW(GainSchedule::exponential(1, 1, bad), std::invalid_argument);
  }
  // vpAdaptiveGain with l0 <= linf has no eq. 5 form with beta > 0.
  EXPECT_THROW(GainSchedule::from_adaptive_gain(0.4, 0.4, 1.0), std::invalid_argument);
  EXPECT_THROW(GainSchedule::from_adaptive_gain(0.3, 0.4, 1.0), std::invalid_argument);
  EXPECT_THROW(GainSchedule::from_adaptive_gain(kNaN, 0.4, 1.0), std::invalid_argument);
  EXPECT_THROW(GainSchedule::from_adaptive_gain(4, 0.4, -1.0), std::invalid_argument);
  try {
    GainSchedule::exponential(1, -2, 1);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos) << e.what();
  }
}

TEST(ServoGainSchedule, RejectsBadArguments) {
  const GainSchedule g = GainSchedule::exponential(1, 1, 1);
  EXPECT_THROW(g(-0.1), std::invalid_argument);
  EXPECT_THROW(g(kNaN), std::invalid_argument);
  EXPECT_THROW(g(kInf), std::invalid_argument);
}

TEST(ServoGainSchedule, DescribeNamesKindAndParameters) {
  EXPECT_EQ(GainSchedule::constant(0.5).describe(), "constant(lambda=0.5)");
  EXPECT_EQ(GainSchedule::linear(2, 0.5, 0.2).describe(),
            "linear(lambda_zero=2, lambda_far=0.5, x_far=0.2)");
  EXPECT_EQ(GainSchedule::exponential(4, 10, 0.4).describe(),
            "exponential(beta=4, gamma=10, delta=0.4)");
}

}  // namespace
}  // namespace hibre::servo
