// Interaction matrices against ViSP (vpFeaturePoint::interaction, vpServo's
// CURRENT / DESIRED / MEAN) and against finite differences of the projection
// of 3D points under a small camera motion (ViSP's exponential map).
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "servo/interaction.hpp"
#include "visp_oracle.hpp"

namespace hibre::servo {
namespace {

using test::PioneerTask;
using test::random_task;

TEST(ServoInteraction, PointMatchesVpFeaturePoint) {
  std::mt19937 rng(1);
  for (int k = 0; k < 100; ++k) {
    const PioneerTask task = random_task(rng, 4);
    const InteractionMatrix ours = points_interaction(task.input.s, task.input.depth);
    const Eigen::MatrixXd visp = test::visp_feature_interaction(task.input.s, task.input.depth);
    EXPECT_LT((ours - visp).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ServoInteraction, EveryDepthChoiceMatchesVpServo) {
  std::mt19937 rng(2);
  for (DepthChoice choice : {DepthChoice::current, DepthChoice::desired, DepthChoice::mean}) {
    for (int k = 0; k < 50; ++k) {
      const PioneerTask task = random_task(rng, 1 + k % 6);
      const ServoInput& in = task.input;
      const InteractionMatrix ours =
          interaction_matrix(choice, in.s, in.depth, in.s_star, in.depth_star);
      const Eigen::MatrixXd visp = test::visp_servo_interaction(task, choice);
      ASSERT_EQ(ours.rows(), visp.rows());
      EXPECT_LT((ours - visp).cwiseAbs().maxCoeff(), 1e-12) << to_string(choice);
    }
  }
}

TEST(ServoInteraction, PredictsTheFeatureVelocityOfAMovingCamera) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 1e-6;
  for (int k = 0; k < 50; ++k) {
    // A 3D point in front of the camera and a random camera screw.
    const vpColVector P0({0.5 * u(rng), 0.5 * u(rng), 2 + u(rng), 1.0});
    vpColVector v(6);
    for (unsigned i = 0; i < 6; ++i) v[i] = u(rng);
    auto project_after = [&](double t) {
      // The camera moved by exp(v t): the point seen from the new frame.
      const vpHomogeneousMatrix c0Mc1 = vpExponentialMap::direct(v, t);
      const vpColVector P1 = c0Mc1.inverse() * P0;
      return Eigen::Vector2d(P1[0] / P1[2], P1[1] / P1[2]);
    };
    const Eigen::Vector2d s_dot = (project_after(dt) - project_after(-dt)) / (2 * dt);
    const Eigen::Matrix<double, 2, 6> L =
        point_interaction(P0[0] / P0[2], P0[1] / P0[2], P0[2]);
    EXPECT_LT((L * test::to_eigen(v) - s_dot).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(ServoInteraction, ReadsOnlyTheDepthsItNeeds) {
  const Eigen::VectorXd s = Eigen::Vector4d(0.1, 0.2, -0.1, 0.0);
  const Eigen::VectorXd s_star = Eigen::Vector4d(0.0, 0.1, -0.2, 0.1);
  const Eigen::VectorXd Z = Eigen::Vector2d(1.0, 2.0);
  const Eigen::VectorXd none;
  EXPECT_NO_THROW(interaction_matrix(DepthChoice::current, s, Z, s_star, none));
  EXPECT_NO_THROW(interaction_matrix(DepthChoice::desired, s, none, s_star, Z));
  EXPECT_THROW(interaction_matrix(DepthChoice::mean, s, Z, s_star, none), std::invalid_argument);
  EXPECT_THROW(interaction_matrix(DepthChoice::current, s, none, s_star, Z),
               std::invalid_argument);
}

TEST(ServoInteraction, RejectsBadInput) {
  const Eigen::VectorXd s = Eigen::Vector4d(0.1, 0.2, -0.1, 0.0);
  const Eigen::VectorXd Z = Eigen::Vector2d(1.0, 2.0);
  EXPECT_THROW(points_interaction(Eigen::Vector3d(0, 0, 0), Z), std::invalid_argument);
  EXPECT_THROW(points_interaction(s, Eigen::Vector3d(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(points_interaction(s, Eigen::Vector2d(1.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(points_interaction(s, Eigen::Vector2d(1.0, -2.0)), std::invalid_argument);
  Eigen::VectorXd s_nan = s;
  s_nan(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(points_interaction(s_nan, Z), std::invalid_argument);
  EXPECT_THROW(interaction_matrix(DepthChoice::current, s, Z, Eigen::VectorXd::Zero(6),
                                  Eigen::VectorXd::Ones(3)),
               std::invalid_argument);
}

TEST(ServoInteraction, DepthChoiceNames) {
  for (DepthChoice c : {DepthChoice::current, DepthChoice::desired, DepthChoice::mean}) {
    EXPECT_EQ(depth_choice_from_string(to_string(c)), c);
  }
  EXPECT_THROW(depth_choice_from_string("average"), std::invalid_argument);
  EXPECT_THROW(depth_choice_from_string(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::servo
