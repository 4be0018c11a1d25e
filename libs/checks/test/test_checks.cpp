// Input checks: every bad input is a std::invalid_argument whose message says
// what and where.
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "checks/checks.hpp"

namespace hibre::checks {
namespace {

std::string message_of(void (*f)()) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ServoChecks, FiniteNamesTheEntry) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 2);
  EXPECT_NO_THROW(require_finite(m, "m"));
  m(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    require_finite(m, "servo: J");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("servo: J: entry (2, 1)"), std::string::npos) << e.what();
  }
}

TEST(ServoChecks, PositiveAndZero) {
  EXPECT_NO_THROW(require_positive(1e-300, "x"));
  EXPECT_THROW(require_positive(0, "x"), std::invalid_argument);
  EXPECT_NO_THROW(require_positive(0, "x", true));
  EXPECT_THROW(require_positive(-1e-300, "x", true), std::invalid_argument);
  EXPECT_THROW(require_positive(std::numeric_limits<double>::infinity(), "x"),
               std::invalid_argument);
}

TEST(ServoChecks, PointFeatures) {
  EXPECT_EQ(require_point_features(Eigen::VectorXd::Zero(8), "s"), 4);
  EXPECT_THROW(require_point_features(Eigen::VectorXd::Zero(0), "s"), std::invalid_argument);
  EXPECT_NE(message_of([] { require_point_features(Eigen::VectorXd::Zero(7), "servo: s"); })
                .find("size 7"),
            std::string::npos);
}

TEST(ServoChecks, Depths) {
  EXPECT_NO_THROW(require_depths(Eigen::Vector2d(1, 2), 2, "Z"));
  EXPECT_THROW(require_depths(Eigen::Vector2d(1, 2), 3, "Z"), std::invalid_argument);
  EXPECT_NE(message_of([] { require_depths(Eigen::Vector2d(1, 0), 2, "servo: Z"); })
                .find("servo: Z[1]"),
            std::string::npos);
  EXPECT_THROW(require_depths(Eigen::Vector2d(-1, 1), 2, "Z"), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::checks
