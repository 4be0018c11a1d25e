// AVOID's behaviour in closed loop, in the simulator core with the Jackal:
// it does not oscillate in a corridor, does not freeze before a wall, gets out
// of a dead end (the potential field's local minimum), and does not try to
// squeeze between posts narrower than itself.
#include <gtest/gtest.h>

#include <cmath>

#include "barn/trial.hpp"
#include "robot/geometry_yaml.hpp"

namespace hibre::barn {
namespace {

world::World room(const std::vector<std::pair<world::Vec2, world::Vec2>>& walls, robot::BasePose start) {
  world::World w;
  w.name = "behaviour";
  for (const auto& [a, b] : walls) {
    world::Wall wall;
    wall.from = a;
    wall.to = b;
    w.walls.push_back(wall);
  }
  w.robot.geometry = robot::load_preset("jackal");
  w.robot.start = start;
  return w;
}

struct Drive {
  TrialResult result;
  std::vector<TraceRow> trace;
};

Drive drive(world::World w, Eigen::Vector2d goal, const TrialConfig& config = {}) {
  Drive run;
  const robot::BasePose start = w.robot.start;
  run.result = run_goal(std::move(w), goal, start, 10, Protocol{}, config, 1, false,
                        [&](const TraceRow& r) { run.trace.push_back(r); });
  return run;
}

TEST(AvoidBehaviour, CorridorNoOscillation) {
  // A 1 m wide corridor, the robot set in off its middle and askew.
  const Drive run = drive(room({{{-1, 0.55}, {12, 0.55}}, {{-1, -0.55}, {12, -0.55}}}, {0, 0.15, 0.15}), {10, 0});
  ASSERT_EQ(run.result.outcome, Outcome::success) << run.result.collided_with;
  // After settling (2 s), the turn rate changes sign (beyond 0.1 rad/s) rarely, and
  // the robot stays near the middle.
  int flips = 0, last = 0;
  double worst = 0;
  for (const auto& r : run.trace) {
    if (r.time < 2) continue;
    worst = std::max(worst, std::abs(r.truth.y));
    const int s = r.omega > 0.1 ? 1 : r.omega < -0.1 ? -1 : 0;
    if (s != 0 && last != 0 && s != last) ++flips;
    if (s != 0) last = s;
  }
  EXPECT_LE(flips, 3);
  EXPECT_LT(worst, 0.2);
  EXPECT_LT(run.result.time, 20);
}

TEST(AvoidBehaviour, WallAheadNoFreeze) {
  const Drive run = drive(room({{{2, -1.5}, {2, 1.5}}}, {0, 0, 0}), {5, 0});
  ASSERT_EQ(run.result.outcome, Outcome::success) << run.result.collided_with;
  // Never stands still for long: the longest time with neither speed.
  double still = 0, longest = 0, since = 0;
  for (const auto& r : run.trace) {
    const bool is_still = std::abs(r.v) < 0.02 && std::abs(r.omega) < 0.02;
    if (is_still && still == 0) since = r.time;
    still = is_still ? r.time - since + 1e-9 : 0;
    longest = std::max(longest, still);
  }
  EXPECT_LT(longest, 1.0);
}

TEST(AvoidBehaviour, DeadEndEscape) {
  // A U open toward the robot, the goal behind its bottom: straight at the goal
  // is the field's local minimum.
  const auto u = room({{{2.5, -1.2}, {2.5, 1.2}}, {{1.0, 1.2}, {2.5, 1.2}}, {{1.0, -1.2}, {2.5, -1.2}}}, {0, 0, 0});
  const Drive run = drive(u, {6, 0});
  EXPECT_EQ(run.result.outcome, Outcome::success) << run.result.collided_with;
}

TEST(AvoidBehaviour, DeepDeadEndNeedsTheEscape) {
  // The robot starts deep in a cup whose bottom faces the goal: the heading
  // choice alone keeps it inside; with the progress monitor, the wall-follower
  // takes it out around an arm.
  const auto cup = room({{{2, -2.5}, {2, 2.5}}, {{-1.5, 2.5}, {2, 2.5}}, {{-1.5, -2.5}, {2, -2.5}}}, {0, 0, 0});
  TrialConfig off;
  off.avoid.progress_window = 1000;
  off.avoid.plan = false;
  EXPECT_EQ(drive(cup, {6, 0}, off).result.outcome, Outcome::timeout);
  TrialConfig follow = off;
  follow.avoid.progress_window = TrialConfig{}.avoid.progress_window;
  const Drive run = drive(cup, {6, 0}, follow);
  EXPECT_EQ(run.result.outcome, Outcome::success) << run.result.collided_with;
  EXPECT_GE(run.result.follows, 1);
}

TEST(AvoidBehaviour, TheFreeSpaceMemoryAloneLeadsOutOfTheDeepDeadEnd) {
  // The same cup with the wall-follower never triggered: the occupancy grid
  // remembers the bottom and the arms, and A* over it leads out past an arm.
  const auto cup = room({{{2, -2.5}, {2, 2.5}}, {{-1.5, 2.5}, {2, 2.5}}, {{-1.5, -2.5}, {2, -2.5}}}, {0, 0, 0});
  TrialConfig planner;
  planner.avoid.progress_window = 1000;
  ASSERT_TRUE(planner.avoid.plan);
  const Drive run = drive(cup, {6, 0}, planner);
  EXPECT_EQ(run.result.outcome, Outcome::success) << run.result.collided_with;
  EXPECT_EQ(run.result.follows, 0);
}

TEST(AvoidBehaviour, PostsNarrowerThanTheRobotAreGoneAround) {
  world::World w = room({}, {0, 0, 0});
  for (double y : {-0.2, 0.2}) w.circles.push_back({world::Circle{{2, y}, 0.075}, 1.0, 90});
  const Drive run = drive(w, {5, 0});
  EXPECT_EQ(run.result.outcome, Outcome::success) << run.result.collided_with;
}

}  // namespace
}  // namespace hibre::barn
