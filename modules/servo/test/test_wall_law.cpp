// The follow-wall law (wall_law.hpp): its goal line, its one-period output
// against the textbook formula, and closed loops on a kinematic robot beside
// a straight wall (the line projected from the true geometry every period):
// the distance and the heading settle, on either side, at several pans.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "servo/wall_law.hpp"

namespace hibre::servo {
namespace {

// The wall face y = wall_y (world), seen from the pose.
ImageLine seen(const robot::Geometry& g, const Eigen::Vector3d& pose, double pan, double wall_y) {
  const Eigen::Rotation2Dd R(pose.z());
  const Eigen::Vector2d p = R.inverse() * (Eigen::Vector2d(pose.x(), wall_y) - pose.head<2>());
  const Eigen::Vector2d d = R.inverse() * Eigen::Vector2d(1, 0);
  return project_floor_line(g, pan, p, d);
}

TEST(WallLaw, GoalIsTheWallAtTheSetDistance) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  const ImageLine s = wall_line_goal(g, WallSide::left, 1.0, 0.8);
  const auto f = floor_line_of(g, 0.8, s);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->distance, 1.0, 1e-12);
  EXPECT_NEAR(f->point.y(), 1.0, 1e-12);  // on the left
  EXPECT_NEAR(std::abs(f->direction.x()), 1.0, 1e-12);
  const auto r = floor_line_of(g, -0.8, wall_line_goal(g, WallSide::right, 1.0, -0.8));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->point.y(), -1.0, 1e-12);  // on the right
  EXPECT_THROW(wall_line_goal(g, WallSide::left, 0, 0.8), std::invalid_argument);
  EXPECT_THROW(wall_side_from_string("up"), std::invalid_argument);
}

TEST(WallLaw, OnePeriodIsTheFeedForwardLaw) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  FollowWallInput in;
  in.s_star = wall_line_goal(g, WallSide::left, 1.0, 0.8);
  in.s = seen(g, {0.0, -0.2, 0.1}, 0.7, 1.0);
  in.pan = 0.7;
  in.speed = 0.3;
  in.lambda = {0.4, 0.6};
  in.omega_max = in.pan_rate_max = 100;
  const FollowWallOutput out = follow_wall_law(g, in);
  ASSERT_FALSE(out.singular);
  const Eigen::Matrix<double, 2, 3> LJ = line_task_jacobian(g, in.pan, in.s);
  const Eigen::Vector2d e(in.s.rho - in.s_star.rho, wrap_angle(in.s.theta - in.s_star.theta));
  const Eigen::Vector2d expected =
      -LJ.rightCols<2>().inverse() * (Eigen::Vector2d(0.4 * e(0), 0.6 * e(1)) + LJ.col(0) * 0.3);
  EXPECT_NEAR(out.twist(0), 0.3, 1e-15);
  EXPECT_LT((out.twist.tail<2>() - expected).cwiseAbs().maxCoeff(), 1e-12);
  // The image then moves as Lambda e asks: s_dot = -Lambda e.
  EXPECT_LT((LJ * out.twist + Eigen::Vector2d(0.4 * e(0), 0.6 * e(1))).norm(), 1e-12);
  // The same line given by its other representative: the same command.
  in.s = {-in.s.rho, in.s.theta + M_PI};
  EXPECT_LT((follow_wall_law(g, in).twist - out.twist).norm(), 1e-12);
  // Limits: both rotations scaled by one factor.
  in.omega_max = in.pan_rate_max = 0.01;
  const FollowWallOutput lim = follow_wall_law(g, in);
  EXPECT_LE(std::max(std::abs(lim.twist(1)), std::abs(lim.twist(2))), 0.01 + 1e-15);
  EXPECT_NEAR(lim.twist(1) * out.twist(2), lim.twist(2) * out.twist(1), 1e-12);
}

TEST(WallLaw, RefusesBadInput) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  FollowWallInput in;
  in.s_star = wall_line_goal(g, WallSide::left, 1.0, 0.8);
  in.s = {NAN, 0};
  EXPECT_THROW(follow_wall_law(g, in), std::invalid_argument);
  in.s = in.s_star;
  in.lambda = {0, 1};
  EXPECT_THROW(follow_wall_law(g, in), std::invalid_argument);
}

struct LoopCase {
  WallSide side;
  double pan_star, y0, heading0, pan0;
};

// 40 s at 0.3 m/s from 0.3 m off the set distance and 0.15 rad off parallel.
TEST(WallLaw, ClosedLoopSettlesOnTheWall) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  const double d_star = 1.0, dt = 0.05;
  for (const LoopCase& c : {LoopCase{WallSide::left, 0.8, -0.3, 0.15, 0.7},
                            LoopCase{WallSide::left, 0.6, 0.25, -0.1, 0.8},
                            LoopCase{WallSide::right, -0.8, 0.3, -0.15, -0.6},
                            LoopCase{WallSide::right, -1.0, -0.2, 0.1, -0.9},
                            LoopCase{WallSide::left, 0.3, -0.3, 0.1, 0.2},
                            LoopCase{WallSide::right, -0.3, 0.3, 0.1, -0.4}}) {
    const double wall_y = c.side == WallSide::left ? d_star : -d_star;
    Eigen::Vector3d pose(0, c.y0, c.heading0);
    double pan = c.pan0, worst_late = 0;
    FollowWallInput in;
    in.s_star = wall_line_goal(g, c.side, d_star, c.pan_star);
    in.speed = 0.3;
    in.lambda = {0.5, 0.5};
    for (int k = 0; k < 800; ++k) {
      in.s = seen(g, pose, pan, wall_y);
      in.pan = pan;
      const FollowWallOutput out = follow_wall_law(g, in);
      ASSERT_FALSE(out.singular) << k;
      pose += dt * Eigen::Vector3d(out.twist(0) * std::cos(pose.z()), out.twist(0) * std::sin(pose.z()),
                                   out.twist(1));
      pan += dt * out.twist(2);
      if (k > 400) worst_late = std::max(worst_late, std::abs(std::abs(pose.y() - wall_y) - d_star));
    }
    EXPECT_LT(worst_late, 0.02) << to_string(c.side) << " pan* " << c.pan_star;
    EXPECT_NEAR(pose.z(), 0, 0.01);
    EXPECT_NEAR(pan, c.pan_star, 0.01);
  }
}

}  // namespace
}  // namespace hibre::servo
