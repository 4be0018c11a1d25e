// Turn-corner's path and steering (turn_corner.hpp) on a kinematic robot:
// round an L's corner on either side and a U turn, from on and off the path;
// the robot keeps its distance from the corner, ends heading along the next
// face, and the pan looks toward it.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot/geometry_yaml.hpp"
#include "servo/turn_corner.hpp"

namespace hibre::servo {
namespace {

struct TurnRun {
  double min_distance = 1e9, max_distance = 0;  // from K, on the arc
  Eigen::Vector3d pose;
  double pan = 0;
  TurnPhase phase = TurnPhase::approach;
};

TurnRun drive(const CornerPlan& plan, Eigen::Vector3d pose, double seconds) {
  const robot::Geometry g = robot::load_preset("hibre2bis");
  TurnOptions o;
  TurnState st;
  TurnRun run;
  const double dt = 0.05;
  for (int k = 0; k * dt < seconds; ++k) {
    const TurnCommand c = turn_corner_step(plan, o, g, pose, run.pan, st);
    if (st.phase == TurnPhase::arc) {
      const double r = (pose.head<2>() - plan.corner).norm();
      run.min_distance = std::min(run.min_distance, r);
      run.max_distance = std::max(run.max_distance, r);
    }
    pose += dt * Eigen::Vector3d(c.twist(0) * std::cos(pose.z()), c.twist(0) * std::sin(pose.z()), c.twist(1));
    run.pan += dt * c.twist(2);
  }
  run.pose = pose;
  run.phase = st.phase;
  return run;
}

TEST(TurnCorner, RoundAnLCornerOnTheLeft) {
  // The wall y = 1 on the left ends at x = 5; the robot 1 m from it, 3 m before the end.
  const CornerPlan plan = plan_corner(0.0, {5, 1}, {-1, 0}, WallSide::left, 1.0, M_PI / 2);
  EXPECT_NEAR(plan.wall_dir.x(), 1, 1e-12);  // turned along the heading
  const TurnRun run = drive(plan, {2, 0, 0}, 30);
  EXPECT_EQ(run.phase, TurnPhase::exit);
  EXPECT_GT(run.min_distance, 0.9);
  EXPECT_LT(run.max_distance, 1.1);
  EXPECT_NEAR(wrap_angle(run.pose.z() - M_PI / 2), 0, 0.05);  // along the next face, +y
  EXPECT_NEAR(run.pose.x(), 6.0, 0.05);                         // R from it
  EXPECT_GT(run.pan, 0.3);                                      // looking left, at the face
}

TEST(TurnCorner, RoundACornerOnTheRightFromOffThePath) {
  const CornerPlan plan = plan_corner(0.1, {5, -1}, {1, 0}, WallSide::right, 0.8, M_PI / 2);
  const TurnRun run = drive(plan, {1, 0.4, 0.1}, 30);
  EXPECT_EQ(run.phase, TurnPhase::exit);
  EXPECT_GT(run.min_distance, 0.7);
  EXPECT_LT(run.max_distance, 0.9);
  EXPECT_NEAR(wrap_angle(run.pose.z() + M_PI / 2), 0, 0.05);
  EXPECT_NEAR(run.pose.x(), 5.8, 0.05);
  EXPECT_LT(run.pan, -0.3);
}

TEST(TurnCorner, AUTurnRoundAPartition) {
  const CornerPlan plan = plan_corner(0.0, {4, 0.6}, {1, 0}, WallSide::left, 0.6, M_PI);
  const TurnRun run = drive(plan, {1, 0, 0}, 25);
  EXPECT_EQ(run.phase, TurnPhase::exit);
  EXPECT_GT(run.min_distance, 0.5);
  EXPECT_NEAR(wrap_angle(run.pose.z() - M_PI), 0, 0.05);
  EXPECT_NEAR(run.pose.y(), 1.2, 0.05);  // back along the partition's other side
}

TEST(TurnCorner, RefusesBadPlans) {
  EXPECT_THROW(plan_corner(0, {1, 1}, {0, 0}, WallSide::left, 1, 1), std::invalid_argument);
  EXPECT_THROW(plan_corner(0, {1, 1}, {1, 0}, WallSide::left, 0, 1), std::invalid_argument);
  EXPECT_THROW(plan_corner(0, {1, 1}, {1, 0}, WallSide::left, 1, 4), std::invalid_argument);
  EXPECT_THROW(plan_corner(0, {NAN, 1}, {1, 0}, WallSide::left, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::servo
