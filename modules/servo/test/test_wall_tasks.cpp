// FollowWall and TurnCorner in the servo module on memq:// (servo_rig.hpp),
// closed on a kinematic hibre2bis beside walls (wall_world.hpp): the wall
// distance settles and holds, DONE on the distance and on the corner (its
// place), the turn round the corner onto the next face, the blend with
// AVOID, Stop, and every exception.
#include <cmath>

#include <gtest/gtest.h>

#include <hibre/empty_t.hpp>
#include <hibre/follow_wall_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/turn_corner_t.hpp>
#include <hibre/wall_result_t.hpp>
#include <hibre/wall_state_t.hpp>

#include "robot/geometry_yaml.hpp"
#include "servo/wall_tasks.hpp"
#include "servo_rig.hpp"
#include "wall_world.hpp"

namespace hibre::servo {
namespace {

using namespace testing;  // NOLINT: the rig and the world

hibre::follow_wall_t follow(const char* until, double distance_m) {
  hibre::follow_wall_t t{};
  t.side = "left";
  t.wall_distance_m = 1.0;
  t.pan = 0.35;
  t.speed = 0.3;
  t.until = until;
  t.distance_m = distance_m;
  t.lambda_rho = t.lambda_theta = 0.5;
  t.ramp_s = 0.5;
  t.timeout_s = 120;
  return t;
}

hibre::turn_corner_t turn() {
  hibre::turn_corner_t t{};
  t.side = "left";
  t.radius_m = 1.0;
  t.angle = M_PI / 2;
  t.speed = 0.25;
  t.look_ahead_m = 1.5;
  t.exit_m = 2.0;
  t.timeout_s = 120;
  return t;
}

struct WallRig {
  Rig rig;
  rt::testing::Record<hibre::wall_state_t> wall_record = rig.record_poster<hibre::wall_state_t>("wall");
  WallWorld world;
  double worst_late = 0;  // |distance - d*| after `settle` periods, on face 0
  WallRig() {
    world.g = robot::load_preset("hibre2bis");
    // An L: the left wall y = 1 up to x = 8, then the corner's inner wall x = 8 toward +y.
    world.faces = {{{-6, 1}, {8, 1}}, {{8, 1}, {8, 12}}};
    world.pose = {0, -0.3, 0.15};
    world.pan = 0.25;
  }
  rt::Reply run(int64_t id, int max_periods, int settle = 1 << 30) {
    const rt::Reply first = rig.wait(id, false);
    if (first.final()) return first;
    for (int k = 0; k < max_periods && !rig.client.latest(id)->final(); ++k) {
      rig.bus.publish(rig.channel_of("line"), world.line(rig.utime));
      rig.bus.publish(rig.channel_of("odometry"), world.odometry(rig.utime));
      rig.period();
      world.move(rig.commands.back());
      if (k > settle && world.current == 0)
        worst_late = std::max(worst_late, std::abs(world.distance_to(world.faces[0]) - 1.0));
    }
    return *rig.client.latest(id);
  }
};

TEST(WallTasks, FollowWallHoldsTheDistanceAndEndsOnTheDistance) {
  WallRig w;
  w.world.faces = {{{-6, 1}, {60, 1}}};
  const rt::Reply r = w.run(w.rig.send("FollowWall", follow("distance", 8.0)), 1000, 400);
  const auto out = w.rig.output<hibre::wall_result_t>(r);
  EXPECT_EQ(out.reason, "distance");
  EXPECT_GE(out.covered_m, 8.0);
  EXPECT_LT(out.covered_m, 8.1);
  EXPECT_LT(w.worst_late, 0.03);  // settled after 20 s: within 3 cm of d*
  EXPECT_NEAR(out.wall_distance_m, 1.0, 0.03);
  EXPECT_NEAR(w.world.pose.theta, 0, 0.03);
  EXPECT_NEAR(w.world.pan, 0.35, 0.03);
  EXPECT_EQ(w.rig.commands.back().q_ri, 0);  // a zero command at the end
  EXPECT_EQ(w.wall_record->back().state, "done");
}

TEST(WallTasks, FollowWallEndsAtTheCornerWithItsPlace) {
  WallRig w;
  const rt::Reply r = w.run(w.rig.send("FollowWall", follow("corner", 0)), 1000);
  const auto out = w.rig.output<hibre::wall_result_t>(r);
  EXPECT_EQ(out.reason, "corner");  // as soon as seen
  ASSERT_TRUE(out.corner_seen);
  EXPECT_NEAR(out.corner_x, 8, 0.02);  // odometry = world here
  EXPECT_NEAR(out.corner_y, 1, 0.02);
  EXPECT_LT(w.world.pose.x, 1.0);  // seen from the start, 8 m ahead
  // With corner_ahead_m, the wall is followed up to 3.5 m before the corner
  // (nearer, the floor at its end is below the image: 2.6 m from the camera).
  WallRig near;
  hibre::follow_wall_t t = follow("corner", 0);
  t.corner_ahead_m = 3.5;
  const auto r2 = near.rig.output<hibre::wall_result_t>(near.run(near.rig.send("FollowWall", t), 1000, 400));
  EXPECT_EQ(r2.reason, "corner");
  EXPECT_NEAR(near.world.pose.x, 4.5, 0.1);
  EXPECT_NEAR(r2.corner_x, 8, 0.02);
  EXPECT_LT(near.worst_late, 0.03);
}

TEST(WallTasks, TurnCornerGoesRoundOntoTheNextFace) {
  WallRig w;
  hibre::follow_wall_t first = follow("corner", 0);
  first.corner_ahead_m = 3.5;
  ASSERT_EQ(w.run(w.rig.send("FollowWall", first), 1000).status, Status::Done);
  double closest = 1e9;
  const int64_t id = w.rig.send("TurnCorner", turn());
  ASSERT_EQ(w.rig.wait(id, false).status, Status::Accepted);
  for (int k = 0; k < 1000 && !w.rig.client.latest(id)->final(); ++k) {
    w.rig.bus.publish(w.rig.channel_of("line"), w.world.line(w.rig.utime));
    w.rig.bus.publish(w.rig.channel_of("odometry"), w.world.odometry(w.rig.utime));
    w.rig.period();
    w.world.move(w.rig.commands.back());
    closest = std::min(closest, std::hypot(w.world.pose.x - 8, w.world.pose.y - 1));
  }
  const rt::Reply r = w.rig.wait(id);
  const auto out = w.rig.output<hibre::wall_result_t>(r);
  EXPECT_EQ(out.reason, "acquired");
  EXPECT_EQ(w.world.current, 1);  // the tracker is on the next face
  EXPECT_GT(closest, 0.85);       // clear of the corner
  EXPECT_GT(out.turned, 0.6);     // at least half the turn
  // Then FollowWall on the next face: it settles 1 m from x = 8, heading +y.
  const rt::Reply f = w.run(w.rig.send("FollowWall", follow("distance", 6.0)), 1000);
  EXPECT_EQ(w.rig.output<hibre::wall_result_t>(f).reason, "distance");
  EXPECT_NEAR(w.world.pose.x, 9.0, 0.05);
  EXPECT_NEAR(w.world.pose.theta, M_PI / 2, 0.05);
}

// The line tracker's frames are a period old when the servo reads them,
// and TurnCorner swings the pan toward the next face: the corner must come
// from the pose and pan of the frame, not the latest ones.
TEST(WallTasks, TurnCornerLocatesTheCornerWithTheFramesPose) {
  WallRig w;
  w.world.pose = {4.0, 0, 0};  // 4 m before the end, which is in view
  w.world.pan = 0.35;
  const int64_t id = w.rig.send("TurnCorner", turn());
  ASSERT_EQ(w.rig.wait(id, false).status, Status::Accepted);
  double worst = 0;
  hibre::line_t frame = w.world.line(w.rig.utime);  // taken now, read next period
  for (int k = 0; k < 40 && !w.rig.client.latest(id)->final(); ++k) {
    w.rig.bus.publish(w.rig.channel_of("line"), frame);
    frame = w.world.line(w.rig.utime);
    w.rig.bus.publish(w.rig.channel_of("odometry"), w.world.odometry(w.rig.utime));
    w.rig.period();
    w.world.move(w.rig.commands.back());
    const hibre::wall_state_t& s = w.wall_record->back();
    if (s.corner_seen) worst = std::max(worst, std::hypot(s.corner_x - 8, s.corner_y - 1));
  }
  EXPECT_GT(std::abs(w.world.pan - 0.35), 0.2);  // the pan did swing
  EXPECT_LT(worst, 0.02);
}

TEST(WallTasks, BlendsWithAvoidanceBoundedByTheClearance) {
  WallRig w;
  w.world.faces = {{{-6, 1}, {60, 1}}};
  const int64_t id = w.rig.send("FollowWall", follow("distance", 50.0));
  w.run(id, 30);
  hibre::qrep_t q{};
  q.header.utime = w.rig.utime;
  q.active = true;
  q.q_rep[0] = -1;
  q.q_rep[1] = 1;
  q.q_rep[2] = 0.2;
  q.nearest_range = 0.1;  // at proximity_stop: mu = mu_min
  w.rig.bus.publish(w.rig.channel_of("qrep"), q);
  w.rig.bus.publish(w.rig.channel_of("line"), w.world.line(w.rig.utime));
  w.rig.bus.publish(w.rig.channel_of("odometry"), w.world.odometry(w.rig.utime));
  w.rig.period();
  const hibre::wall_state_t& s = w.wall_record->back();
  ASSERT_TRUE(s.blending);
  EXPECT_NEAR(s.mu, 0.05, 1e-12);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.command[j], 0.05 * s.q_task[j] + 0.95 * q.q_rep[j], 1e-12);
  // Stop interrupts it with a zero command.
  const int64_t stop = w.rig.send("Stop", hibre::empty_t{});
  w.rig.periods(2);
  EXPECT_EQ(w.rig.wait(stop).status, Status::Done);
  EXPECT_EQ(w.rig.wait(id).status, Status::Interrupted);
  EXPECT_EQ(w.rig.commands.back().q_ri, 0);
  EXPECT_EQ(w.rig.commands.back().q_pan, 0);
}

TEST(WallTasks, LineLostAfterTheGap) {
  WallRig w;
  w.world.faces = {{{-6, 1}, {60, 1}}};
  const int64_t id = w.rig.send("FollowWall", follow("distance", 50.0));
  w.run(id, 20);
  w.world.faces.clear();  // the wall disappears
  const rt::Reply r = w.run(id, 100);
  EXPECT_EQ(r.exception, kLineLost);
  EXPECT_NE(r.message.find("lost"), std::string::npos) << r.message;
  EXPECT_EQ(w.rig.commands.back().q_le, 0);
}

// A line of the other side (TrackLine asked for the right wall) is no line.
TEST(WallTasks, ALineOfTheOtherSideIsNoLine) {
  WallRig w;
  w.world.faces = {{{-6, 1}, {60, 1}}};
  w.world.side = "right";
  const rt::Reply r = w.run(w.rig.send("FollowWall", follow("distance", 50.0)), 100);
  EXPECT_EQ(r.exception, kLineLost);
  EXPECT_NE(r.message.find("on the right, the task's is on the left"), std::string::npos) << r.message;
}

// Line posters that claim validity with unusable numbers are no line: after
// the gap, line_lost naming why; the module goes on serving.
TEST(WallTasks, UnusableLinePostersAreNoLine) {
  WallRig w;
  w.world.faces = {{{-6, 1}, {60, 1}}};
  const int64_t id = w.rig.send("FollowWall", follow("distance", 50.0));
  w.run(id, 20);
  for (int k = 0; k < 30 && !w.rig.client.latest(id)->final(); ++k) {
    hibre::line_t l = w.world.line(w.rig.utime);
    if (k % 2) l.rho = std::nan(""); else l.px = 0;
    w.rig.bus.publish(w.rig.channel_of("line"), l);
    w.rig.bus.publish(w.rig.channel_of("odometry"), w.world.odometry(w.rig.utime));
    w.rig.period();
  }
  const rt::Reply r = *w.rig.client.latest(id);
  EXPECT_EQ(r.exception, kLineLost);
  EXPECT_NE(r.message.find("unusable"), std::string::npos) << r.message;
  EXPECT_EQ(w.rig.commands.back().q_ri, 0);
  // Still serving: a new FollowWall on good lines runs.
  const rt::Reply again = w.run(w.rig.send("FollowWall", follow("distance", 1.0)), 200);
  EXPECT_EQ(w.rig.output<hibre::wall_result_t>(again).reason, "distance");
}

TEST(WallTasks, ExceptionsAndBadRequests) {
  {
    WallRig w;  // nothing comes: no line within acquire_s
    int64_t id = w.rig.send("FollowWall", follow("corner", 0));
    EXPECT_EQ(w.rig.wait(id, false).status, Status::Accepted);
    w.rig.periods(30);
    EXPECT_EQ(w.rig.wait(id).exception, kLineLost);
    // Lines, but no odometry.
    id = w.rig.send("FollowWall", follow("corner", 0));
    EXPECT_EQ(w.rig.wait(id, false).status, Status::Accepted);
    for (int k = 0; k < 30; ++k) {
      w.rig.bus.publish(w.rig.channel_of("line"), w.world.line(w.rig.utime));
      w.rig.period();
    }
    EXPECT_EQ(w.rig.wait(id).exception, kNoOdometry);
  }
  {
    WallRig w;
    w.world.faces = {{{-6, 1}, {60, 1}}};
    hibre::follow_wall_t t = follow("corner", 3.0);  // no corner in 3 m
    EXPECT_EQ(w.run(w.rig.send("FollowWall", t), 400).exception, kNoCorner);
    t = follow("distance", 50);
    t.timeout_s = 2;
    EXPECT_EQ(w.run(w.rig.send("FollowWall", t), 400).exception, kTimeout);
    // TurnCorner with no corner seen nor remembered.
    EXPECT_EQ(w.run(w.rig.send("TurnCorner", turn()), 30).exception, kNoCorner);  // after acquire_s
  }
  WallRig w;
  auto refused = [&](const auto& req, const char* service, const std::string& field) {
    const rt::Reply r = w.rig.wait(w.rig.send(service, req));
    EXPECT_EQ(r.exception, rt::exc::kInvalidArgument);
    EXPECT_NE(r.message.find(field), std::string::npos) << r.message;
  };
  hibre::follow_wall_t f = follow("corner", 0);
  f.side = "up";
  refused(f, "FollowWall", "side");
  f = follow("wall", 0);
  refused(f, "FollowWall", "until");
  f = follow("distance", 0);
  refused(f, "FollowWall", "distance_m");
  f = follow("corner", 0);
  f.speed = std::nan("");
  refused(f, "FollowWall", "speed");
  f = follow("corner", 0);
  f.wall_distance_m = -1;
  refused(f, "FollowWall", "wall_distance_m");
  hibre::turn_corner_t t = turn();
  t.angle = 4;
  refused(t, "TurnCorner", "angle");
  t = turn();
  t.radius_m = 0;
  refused(t, "TurnCorner", "radius_m");
  t = turn();
  t.speed = 5;
  refused(t, "TurnCorner", "speed");
  EXPECT_TRUE(w.rig.commands.empty());
}

}  // namespace
}  // namespace hibre::servo
