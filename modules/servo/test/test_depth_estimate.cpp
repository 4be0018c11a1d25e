// The current-depth estimate (apparent size) against the true depths of
// projected targets.
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "servo/depth_estimate.hpp"

namespace hibre::servo {
namespace {

// A 0.2 m square target centred `depth` ahead of the camera, `lateral` to its
// right, turned by `yaw` about its vertical axis; returns s (normalized).
Eigen::VectorXd project_square(double depth, double lateral, double yaw, Eigen::VectorXd* true_depths = nullptr) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::VectorXd s(8);
  if (true_depths) true_depths->resize(4);
  const double c[4][2] = {{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = Eigen::Vector3d(lateral, 0, depth) + R * Eigen::Vector3d(c[i][0], c[i][1], 0);
    s(2 * i) = p.x() / p.z();
    s(2 * i + 1) = p.y() / p.z();
    if (true_depths) (*true_depths)(i) = p.z();
  }
  return s;
}

TEST(ServoDepthEstimate, ExactForATargetParallelToTheImage) {
  const Eigen::VectorXd s_star = project_square(1.0, 0, 0);
  for (double depth : {0.7, 1.5, 4.0, 9.0}) {
    for (double lateral : {0.0, 0.4, -1.2}) {
      const Eigen::VectorXd s = project_square(depth, lateral, 0);
      const auto z = depth_from_apparent_size(s, s_star, 1.0);
      ASSERT_TRUE(z);
      ASSERT_EQ(z->size(), 4);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR((*z)(i), depth, 1e-9 * depth) << depth << " " << lateral;
    }
  }
}

TEST(ServoDepthEstimate, WithinTheStatedBoundForAnObliqueTarget) {
  const Eigen::VectorXd s_star = project_square(1.0, 0, 0);
  for (double deg : {10.0, 25.0, 40.0}) {
    const double yaw = deg * M_PI / 180;
    Eigen::VectorXd Z;
    const Eigen::VectorXd s = project_square(3.0, 0, yaw, &Z);
    const auto z = depth_from_apparent_size(s, s_star, 1.0);
    ASSERT_TRUE(z);
    const double ratio = (*z)(0) / Z.mean();
    const double bound = std::sqrt(2 / (1 + std::cos(yaw) * std::cos(yaw)));
    EXPECT_GT(ratio, 1.0) << deg;
    EXPECT_NEAR(ratio, bound, 0.01) << deg;
  }
}

TEST(ServoDepthEstimate, CoincidentPointsGiveNoDepthAndBadInputThrows) {
  const Eigen::VectorXd s_star = project_square(1.0, 0, 0);
  const Eigen::VectorXd same = Eigen::VectorXd::Constant(8, 0.1);
  EXPECT_FALSE(depth_from_apparent_size(same, s_star, 1.0));
  EXPECT_THROW(depth_from_apparent_size(s_star, same, 1.0), std::invalid_argument);
  EXPECT_THROW(depth_from_apparent_size(s_star, s_star, 0.0), std::invalid_argument);
  EXPECT_THROW(depth_from_apparent_size(s_star.head(6), s_star, 1.0), std::invalid_argument);
  Eigen::VectorXd nan = s_star;
  nan(3) = std::nan("");
  EXPECT_THROW(depth_from_apparent_size(nan, s_star, 1.0), std::invalid_argument);
  EXPECT_NEAR(feature_spread(s_star), 0.1 * std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace hibre::servo
