// The avoid module through the runtime on memq://: its poster is the core's
// output for the same scan and pose; goal mode's command and its end; bad
// scans and bad requests leave the module running.
#include <gtest/gtest.h>

#include <cmath>

#include <hibre/avoid_goal_t.hpp>
#include <hibre/avoid_result_t.hpp>
#include <hibre/avoid_state_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/scan_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "avoid/avoid.hpp"
#include "avoid/avoid_module.hpp"
#include "robot/geometry_yaml.hpp"
#include "runtime/testing/rig.hpp"
#include "scan_builder.hpp"

namespace hibre::avoid {
namespace {

using S = rt::Reply::Status;

struct AvoidRig : rt::testing::Rig {
  AvoidRig() : Rig(make_spec()) {}
  rt::testing::Record<hibre::avoid_state_t> posters = record_poster<hibre::avoid_state_t>("avoid");
  rt::testing::Record<hibre::wheel_command_t> commands = record_poster<hibre::wheel_command_t>("command");

  static hibre::scan_t to_message(const test::ScanBuilder& b) {
    hibre::scan_t s{};
    s.angle_min = static_cast<float>(b.angle_min);
    s.angle_increment = static_cast<float>(b.angle_increment);
    s.range_max = static_cast<float>(b.range_max);
    s.n = static_cast<int16_t>(b.ranges.size());
    s.ranges = b.ranges;
    s.valid = b.valid;
    return s;
  }
  void pose(double x, double y, double theta) {
    hibre::odometry_t o{};
    o.x = x;
    o.y = y;
    o.theta = theta;
    feed("odometry", o);
  }
  void scan(const hibre::scan_t& s) {
    feed("scan", s);
    periods(1);
  }
};

// The core fed what the module was fed, by hand: the module must only wire it.
Output core_step(const hibre::scan_t& s, double time) {
  Avoid core(Config{}, Robot{robot::load_robot("hibre2bis"), LaserMount{}});
  Input in;
  in.time = time;
  in.scan = {s.ranges.data(), s.valid.data(), s.n, s.angle_min, s.angle_increment, s.range_max};
  return core.step(in);
}

TEST(AvoidModule, ThePosterIsTheCoresOutputForAWallAhead) {
  AvoidRig rig;
  rig.pose(0, 0, 0);
  const hibre::scan_t wall = AvoidRig::to_message(test::ScanBuilder().wall_across(0.7).point(0.5, 0.3));
  rig.periods(2);
  EXPECT_TRUE(rig.posters->empty()) << "no scan, no step";
  rig.scan(wall);
  ASSERT_EQ(rig.posters->size(), 1u);
  const hibre::avoid_state_t& p = rig.posters->back();
  const Output want = core_step(wall, 0.0);
  ASSERT_TRUE(want.active);  // a case that exercises the field
  EXPECT_TRUE(p.active);
  EXPECT_EQ(p.mode, "repulse");
  EXPECT_DOUBLE_EQ(p.force[0], want.force.x());
  EXPECT_DOUBLE_EQ(p.force[1], want.force.y());
  EXPECT_LT(p.force[0], 0) << "the wall ahead pushes back";
  EXPECT_DOUBLE_EQ(p.nearest_range, want.nearest_range);
  EXPECT_DOUBLE_EQ(p.nearest_bearing, want.nearest_bearing);
  EXPECT_DOUBLE_EQ(p.q_rep[0], want.q_rep.q_ri);
  EXPECT_DOUBLE_EQ(p.q_rep[1], want.q_rep.q_le);
  EXPECT_NE(p.q_rep[0], p.q_rep[1]) << "head-on, it turns instead of freezing";
  EXPECT_FALSE(p.has_goal);
  EXPECT_TRUE(rig.commands->empty()) << "without a goal, avoid commands nothing itself";
}

TEST(AvoidModule, NothingNearIsInactiveAndStill) {
  AvoidRig rig;
  rig.pose(0, 0, 0);
  rig.scan(AvoidRig::to_message(test::ScanBuilder().wall_across(5.0)));
  ASSERT_EQ(rig.posters->size(), 1u);
  EXPECT_FALSE(rig.posters->back().active);
  EXPECT_EQ(rig.posters->back().mode, "idle");
  EXPECT_EQ(rig.posters->back().q_rep[0], 0);
  EXPECT_EQ(rig.posters->back().q_rep[1], 0);
}

TEST(AvoidModule, GotoGoalDrivesTowardTheGoalAndEndsWithAZeroCommand) {
  AvoidRig rig;
  rig.pose(0, 0, 0);
  const hibre::scan_t open = AvoidRig::to_message(test::ScanBuilder());
  hibre::avoid_goal_t g{};
  g.x = 3;
  g.y = 0;
  g.timeout_s = 10;
  const int64_t id = rig.send("GotoGoal", g);
  for (int i = 0; i < 5; ++i) rig.scan(open);
  ASSERT_FALSE(rig.commands->empty());
  EXPECT_GT(rig.commands->back().q_ri, 0);
  EXPECT_GT(rig.commands->back().q_le, 0);
  EXPECT_TRUE(rig.posters->back().has_goal);
  EXPECT_NEAR(rig.posters->back().goal_distance, 3.0, 1e-9);
  rig.pose(2.95, 0, 0);  // the robot got there
  for (int i = 0; i < 3; ++i) rig.scan(open);
  const rt::Reply r = rig.wait(id);
  ASSERT_EQ(r.status, S::Done) << r.exception << ": " << r.message;
  EXPECT_EQ(rig.commands->back().q_ri, 0);
  EXPECT_EQ(rig.commands->back().q_le, 0);
}

TEST(AvoidModule, BadGoalsAreRefused) {
  AvoidRig rig;
  hibre::avoid_goal_t g{};
  g.x = std::nan("");
  g.timeout_s = 1;
  EXPECT_EQ(rig.call("GotoGoal", g).status, S::Error);
  g.x = 1;
  g.timeout_s = -1;
  const rt::Reply r = rig.call("GotoGoal", g);
  EXPECT_EQ(r.status, S::Error);
  EXPECT_NE(r.message.find("timeout_s"), std::string::npos) << r.message;
}

TEST(AvoidModule, AnUnusableScanIsSkippedAndTheNextOneUsed) {
  AvoidRig rig;
  rig.pose(0, 0, 0);
  hibre::scan_t bad = AvoidRig::to_message(test::ScanBuilder().wall_across(0.7));
  bad.angle_increment = std::nanf("");
  rig.scan(bad);
  ASSERT_EQ(rig.posters->size(), 1u);
  EXPECT_FALSE(rig.posters->back().active) << "no command from a scan the core refused";
  rig.scan(AvoidRig::to_message(test::ScanBuilder().wall_across(0.7)));
  ASSERT_EQ(rig.posters->size(), 2u);
  EXPECT_TRUE(rig.posters->back().active);
}

TEST(AvoidModule, AParameterChangeRebuildsTheCore) {
  AvoidRig rig;
  rig.pose(0, 0, 0);
  const hibre::scan_t wall = AvoidRig::to_message(test::ScanBuilder().wall_across(0.7));
  EXPECT_EQ(rig.set("influence_distance", "0.2").status, S::Done);
  rig.scan(wall);
  ASSERT_EQ(rig.posters->size(), 1u);
  EXPECT_FALSE(rig.posters->back().active) << "0.7 m ahead is beyond a 0.2 m influence";
}

}  // namespace
}  // namespace hibre::avoid
