// The AVOID core: modes, outputs, the escapes' state machine, bad input.
// Closed-loop behaviour in the simulator is tested in bench/barn/test.
#include <gtest/gtest.h>

#include <cmath>

#include "avoid/avoid.hpp"
#include "scan_builder.hpp"

namespace hibre::avoid {
namespace {

Robot jackal_like() {
  Robot r;
  r.geometry.wheel_radius = 0.1;
  r.geometry.half_axle = 0.19;
  r.geometry.footprint.polygon = {{-0.254, -0.215}, {0.254, -0.215}, {0.254, 0.215}, {-0.254, 0.215}};
  r.laser = {0.12, 0, 0};
  return r;
}

Input at(double t, const test::ScanBuilder& s, robot::BasePose pose = {}) {
  Input in;
  in.time = t;
  in.odom = pose;
  in.scan = s.view();
  return in;
}

TEST(Avoid, NothingNearNoGoalIsIdle) {
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder s;
  s.point(3, 0);  // beyond the influence distance
  const Output o = a.step(at(0, s));
  EXPECT_EQ(o.mode, Mode::idle);
  EXPECT_FALSE(o.active);
  EXPECT_EQ(o.v, 0);
  EXPECT_EQ(o.q_rep.q_ri, 0);
  EXPECT_TRUE(o.has_nearest);
  EXPECT_NEAR(o.nearest_range, 3.12 - 0.254, 1e-5);
}

TEST(Avoid, HeadOnObstacleTurnsTheRobotInsteadOfFreezingIt) {
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder s;
  s.point(0.5, 0);  // 0.366 m ahead of the front
  const Output o = a.step(at(0, s));
  EXPECT_EQ(o.mode, Mode::repulse);
  EXPECT_TRUE(o.active);
  EXPECT_LT(o.force.x(), 0);
  EXPECT_NEAR(o.force.y(), 0, 1e-9);
  EXPECT_LT(o.v, 0);      // away from it ...
  EXPECT_NE(o.omega, 0);  // ... and around it: the tangential term
  EXPECT_NEAR(o.nearest_bearing, 0, 1e-9);
  // q_rep is the same motion as wheel speeds (v + DY w) / r, (v - DY w) / r.
  EXPECT_NEAR(o.q_rep.q_ri, (o.v + 0.19 * o.omega) / 0.1, 1e-9);
  EXPECT_NEAR(o.q_rep.q_le, (o.v - 0.19 * o.omega) / 0.1, 1e-9);
}

TEST(Avoid, ObstacleFrontLeftTurnsRightAndTheSideSticks) {
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder s;
  s.point(0.5, 0.3);
  const Output o = a.step(at(0, s));
  EXPECT_LT(o.omega, 0);
  EXPECT_EQ(a.state().tangent_sign, -1);
  // Then dead ahead: it keeps turning the same way (hysteresis), no flip.
  test::ScanBuilder ahead;
  ahead.point(0.5, 0);
  EXPECT_LT(a.step(at(0.1, ahead)).omega, 0);
}

TEST(Avoid, GoalModeDrivesToTheGoalAndArrives) {
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder empty;
  Input in = at(0, empty);
  in.goal = Vec2(5, 0);
  Output o = a.step(in);
  EXPECT_EQ(o.mode, Mode::goal);
  EXPECT_GT(o.v, 0.5);
  EXPECT_NEAR(o.omega, 0, 1e-9);
  in.goal = Vec2(0, 5);  // to the left: turns left on the spot first
  in.time = 0.1;
  o = a.step(in);
  EXPECT_GT(o.omega, 0);
  EXPECT_EQ(o.v, 0);
  in.goal = Vec2(0.1, 0.05);
  in.time = 0.2;
  o = a.step(in);
  EXPECT_EQ(o.mode, Mode::arrived);
  EXPECT_EQ(o.v, 0);
  EXPECT_EQ(o.omega, 0);
}

TEST(Avoid, GoalInTheOdometryFrame) {
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder empty;
  Input in = at(0, empty, {1, 1, M_PI / 2});
  in.goal = Vec2(1, 4);  // straight ahead of a robot facing +y
  const Output o = a.step(in);
  EXPECT_GT(o.v, 0.5);
  EXPECT_NEAR(o.heading, 0, 1e-9);
}

TEST(Avoid, TwoPostsTooCloseForTheRobotItGoesAround) {
  // The local minimum: posts 0.3 m apart straight toward the goal; a 0.43 m
  // wide robot cannot pass, the field's sum points back at the goal's line.
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder s;
  s.point(1.0, 0.15).point(1.0, -0.15);
  Input in = at(0, s);
  in.goal = Vec2(5, 0);
  const Output o = a.step(in);
  EXPECT_EQ(o.mode, Mode::goal);
  EXPECT_GT(std::abs(o.heading), 0.2);  // a heading past the posts, not between them
  EXPECT_NE(o.omega, 0);
}

// hibre2bis' footprint: 0.8 m x 0.6 m, wider than the default pass_radius assumes.
Robot wide() {
  Robot r = jackal_like();
  r.geometry.half_axle = 0.25;
  r.geometry.footprint.polygon = {{-0.45, -0.3}, {0.35, -0.3}, {0.35, 0.3}, {-0.45, 0.3}};
  return r;
}

TEST(Avoid, AGapTooNarrowForAWideRobotIsNotOpen) {
  // 0.56 m between two posts: a disc of the default pass_radius (0.25 m)
  // passes, a 0.6 m wide body does not.
  Avoid a(Config{}, wide());
  test::ScanBuilder s;
  s.point(1.2, 0.28).point(1.2, -0.28);
  Input in = at(0, s);
  in.goal = Vec2(5, 0);
  const Output o = a.step(in);
  EXPECT_GT(std::abs(o.heading), 0.2);  // past the posts, not between them
}

TEST(Avoid, BesidePostsThatEveryTurnHitsItCreepsAhead) {
  // Posts 6 cm off both flanks, near the front corners: any turn on the spot
  // sweeps a corner into one, the goal is behind (no straight drive toward
  // it), and the robot was set down here (no trail to back up on). Moving
  // straight ahead along the posts is safe and is what frees the turn.
  Avoid a(Config{}, wide());
  test::ScanBuilder s;
  s.point(0.2, 0.36).point(0.2, -0.36);
  Input in = at(0, s);
  in.goal = Vec2(-4, 0.5);
  const Output o = a.step(in);
  EXPECT_GT(o.v, 0);
  EXPECT_EQ(o.omega, 0);
}

TEST(Avoid, AHeadingLimitKeepsTheGoalWithinReach) {
  // A wall across, the goal behind it: the open headings run along the wall,
  // 1 rad off the goal's bearing. With goal_heading_limit = 0.8 none of them
  // is taken (a pan camera keeps the target in view); without, one is.
  for (const double limit : {M_PI, 0.8}) {
    Config c;
    c.goal_heading_limit = limit;
    Avoid a(c, jackal_like());
    test::ScanBuilder s;
    s.wall_across(0.8);
    double worst = 0;
    for (double t = 0; t < 3; t += 0.1) {
      Input in = at(t, s);
      in.goal = Vec2(3, 0.3);
      worst = std::max(worst, std::abs(std::remainder(a.step(in).heading - std::atan2(0.3, 3.0), 2 * M_PI)));
    }
    if (limit < M_PI) {
      EXPECT_LE(worst, limit + 1e-9);
    } else {
      EXPECT_GT(worst, 0.95);
    }
  }
  Config bad;
  bad.goal_heading_limit = 0;
  EXPECT_THROW(Avoid(bad, jackal_like()), std::invalid_argument);
}

TEST(Avoid, WallAheadWithoutProgressStartsFollowingIt) {
  Config c;
  Avoid a(c, jackal_like());
  test::ScanBuilder s;
  s.wall_across(0.6);  // a long wall 0.35 m ahead of the front, goal behind it
  Input in = at(0, s);
  in.goal = Vec2(4, 0);
  Mode mode = Mode::idle;
  // The robot is held in place (nothing moves it here): no progress.
  for (double t = 0; t <= c.progress_window + 0.5; t += 0.1) {
    in.time = t;
    mode = a.step(in).mode;
    if (t < c.progress_window - 0.1) {
      EXPECT_NE(mode, Mode::follow_right) << t;
    }
  }
  EXPECT_EQ(mode, Mode::follow_right);
  EXPECT_EQ(a.state().traps, 1);
  EXPECT_NEAR(a.state().hit_distance, 4, 1e-9);
}

TEST(Avoid, TheFirstFollowKeepsTheWallOnTheSideItIsOn) {
  // Going along a wall on its left (0.1 m off the flank), the goal ahead and
  // to the right beyond a wall across: held without progress, it follows
  // with the wall on the left, on the way it was going, not turning back
  // (fig13: down the U's open face, round its corner). Mirrored, the right.
  for (const double side : {1.0, -1.0}) {
    Config c;
    Avoid a(c, jackal_like());
    test::ScanBuilder s;
    s.wall_along(side * 0.315).wall_across(1.6);
    Input in = at(0, s);
    in.goal = Vec2(4, -side * 1.0);
    Mode mode = Mode::idle;
    for (double t = 0; t <= c.progress_window + 0.5; t += 0.1) {
      in.time = t;
      mode = a.step(in).mode;
    }
    EXPECT_EQ(mode, side > 0 ? Mode::follow_left : Mode::follow_right) << side;
    EXPECT_EQ(a.state().traps, 1);
  }
}

TEST(Avoid, ATrapInTheOpenDoesNotTurnTheFirstFollowAtAWallAround) {
  // Held without progress where nothing is near (a servo driving slowly
  // while AVOID is inactive), then, once it has progressed, along a wall on
  // its left with the goal beyond a wall across: the follow at the wall
  // keeps the wall on the left, as a first follow does. Counted as a trap,
  // the open one made it take the other side: a U-turn (nav_fig13_check).
  Config c;
  Avoid a(c, jackal_like());
  test::ScanBuilder open, walls;
  open.point(3.5, 2.5);
  walls.wall_along(0.315).wall_across(1.6);
  Input in = at(0, open);
  in.goal = Vec2(4, -1);
  double t = 0;
  for (; t <= c.progress_window + 0.5; t += 0.1) in.time = t, a.step(in);
  EXPECT_TRUE(a.state().mode == Mode::follow_left || a.state().mode == Mode::follow_right);
  EXPECT_EQ(a.state().traps, 0);
  in.odom = {0.5, -0.1, 0};  // 0.5 m closer to the goal, its heading open: back to goal mode
  in.time = t += 0.1;
  EXPECT_EQ(a.step(in).mode, Mode::goal);
  in.scan = walls.view();
  Mode mode = Mode::idle;
  for (const double t0 = t; t <= t0 + c.progress_window + 0.5; t += 0.1) in.time = t, mode = a.step(in).mode;
  EXPECT_EQ(mode, Mode::follow_left);
  EXPECT_EQ(a.state().traps, 1);
}

// Posts hugging the front and both front corners: no turn and no forward move is safe.
test::ScanBuilder boxed_in() {
  test::ScanBuilder s;
  s.wall_across(0.42).wall_along(0.26).wall_along(-0.26);
  return s;
}

TEST(Avoid, BoxedInItBacksUpTheWayItCame) {
  Avoid a(Config{}, jackal_like());
  const test::ScanBuilder s = boxed_in();
  // It drove in straight along x: the corridor behind it is its own trail.
  Output o;
  for (int i = 0; i <= 12; ++i) {
    Input in = at(0.1 * i, s, {-0.6 + 0.05 * i, 0, 0});
    in.goal = Vec2(4, 0.5);
    o = a.step(in);
  }
  EXPECT_EQ(o.mode, Mode::back_up);
  EXPECT_LT(o.v, 0);
}

TEST(Avoid, BoxedInWhereItNeverWasItDoesNotReverseBlind) {
  // Set down boxed in (no trail behind it): what is behind a 180-degree
  // laser is unknown, so it does not reverse into it.
  Avoid a(Config{}, jackal_like());
  const test::ScanBuilder s = boxed_in();
  Input in = at(0, s);
  in.goal = Vec2(4, 0.5);
  const Output o = a.step(in);
  EXPECT_NE(o.mode, Mode::back_up);
  EXPECT_GE(o.v, 0);
  // Turned askew to its trail, it does not reverse off it either.
  Avoid b(Config{}, jackal_like());
  Output ob;
  for (int i = 0; i <= 12; ++i) {
    Input bin = at(0.1 * i, s, {-0.6 + 0.05 * i, 0, i == 12 ? 1.2 : 0.0});
    bin.goal = Vec2(4, 0.5);
    ob = b.step(bin);
  }
  EXPECT_NE(ob.mode, Mode::back_up);
}

TEST(Avoid, FollowThatLeadsAwayFromTheGoalSwapsSides) {
  Config c;
  Avoid a(c, jackal_like());
  test::ScanBuilder s;
  s.wall_across(0.6);
  Input in = at(0, s);
  in.goal = Vec2(4, 0);
  Mode mode = Mode::idle;
  double t = 0;
  for (; t <= c.progress_window + 0.5; t += 0.1) {
    in.time = t;
    mode = a.step(in).mode;
  }
  ASSERT_EQ(mode, Mode::follow_right);
  // The boundary leads it away from the goal (odometry moves it back), 0.5 m
  // farther and then 2.6 m farther than where it met the wall (the limit: 2 m).
  ASSERT_LT(c.follow_retreat, 2.5);
  in.time = t += 0.1;
  in.odom = {-0.5, 0, 0};
  EXPECT_EQ(a.step(in).mode, Mode::follow_right);
  in.time = t += 0.1;
  in.odom = {-2.6, 0, 0};
  mode = a.step(in).mode;
  EXPECT_EQ(mode, Mode::follow_left);
  // The other side may retreat twice as far (a zig-zag search of the boundary).
  in.time = t += 0.1;
  in.odom = {-2 * c.follow_retreat + 0.2, 0, 0};
  EXPECT_EQ(a.step(in).mode, Mode::follow_left);
  in.time = t += 0.1;
  in.odom = {-2 * c.follow_retreat - 0.2, 0, 0};
  EXPECT_EQ(a.step(in).mode, Mode::follow_right);
}

TEST(Avoid, BadInputIsAnErrorNotACrash) {
  Avoid a(Config{}, jackal_like());
  test::ScanBuilder s;
  Input in = at(1, s);
  a.step(in);
  in.time = 0.5;
  EXPECT_THROW(a.step(in), std::invalid_argument);  // time went back
  in.time = 2;
  in.odom.x = NAN;
  EXPECT_THROW(a.step(in), std::invalid_argument);
  in.odom.x = 0;
  in.goal = Vec2(NAN, 0);
  EXPECT_THROW(a.step(in), std::invalid_argument);
  Config bad;
  bad.influence_distance = -1;
  EXPECT_THROW(Avoid(bad, jackal_like()), std::invalid_argument);
  bad = Config{};
  bad.directions = 3;
  EXPECT_THROW(Avoid(bad, jackal_like()), std::invalid_argument);
}

TEST(Avoid, DeterministicGivenItsInputs) {
  Avoid a(Config{}, jackal_like()), b(Config{}, jackal_like());
  test::ScanBuilder s;
  s.point(0.9, 0.2).wall_along(0.8);
  for (int i = 0; i < 20; ++i) {
    Input in = at(0.1 * i, s, {0.01 * i, 0, 0.02 * i});
    in.goal = Vec2(4, 1);
    const Output oa = a.step(in), ob = b.step(in);
    EXPECT_EQ(oa.v, ob.v);
    EXPECT_EQ(oa.omega, ob.omega);
    EXPECT_EQ(oa.mode, ob.mode);
  }
}

}  // namespace
}  // namespace hibre::avoid
