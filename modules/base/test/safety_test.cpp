// The safety layer's core on plain data: the sweep of the footprint along the
// commanded arc, the cap, and the driver braking before a wall in closed loop
// (the points re-seen from the integrated pose every period, as the laser
// would), for each preset, at full speed.
#include "base/safety.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base/driver.hpp"
#include "robot/geometry_yaml.hpp"

namespace hibre::base {
namespace {

using Vec2 = Eigen::Vector2d;

// A wall across the way at x = x0 (in B), from y = -2 to 2, a point every 2 cm.
std::vector<Vec2> wall_at(double x0) {
  std::vector<Vec2> out;
  for (double y = -2; y <= 2; y += 0.02) out.emplace_back(x0, y);
  return out;
}

robot::WheelCommand forward(const robot::Geometry& g, double v, double w = 0) {
  return robot::to_wheels(g, {v, w, 0});
}

TEST(Safety, NothingNearLeavesTheCommandAsItIs) {
  const robot::Geometry g = robot::load_preset("jackal");
  const SafetyVerdict v = check(g, {}, wall_at(6.0), forward(g, 2.0), 2.0, g.wheel_accel_max);
  EXPECT_EQ(v.state, SafetyState::Clear);
  EXPECT_EQ(v.scale, 1.0);
  EXPECT_TRUE(std::isinf(v.free_distance));
}

TEST(Safety, TheFreeLengthIsTheGapToTheFrontLessTheMargin) {
  const robot::Geometry g = robot::load_preset("jackal");  // front at x = 0.254
  const double d = free_arc_length(g.footprint, wall_at(1.254), 0, 1, 3.0, 0.05);
  EXPECT_NEAR(d, 1.0 - 0.05, 0.021);  // one step of the sweep
  EXPECT_LE(d, 0.95);                 // never longer than the truth
}

TEST(Safety, AWallAtTheMarginStopsAndAWallBehindDoesNot) {
  const robot::Geometry g = robot::load_preset("jackal");
  const auto wall = wall_at(0.254 + 0.04);  // inside the 5 cm margin
  const SafetyVerdict ahead = check(g, {}, wall, forward(g, 1.0), 0, g.wheel_accel_max);
  EXPECT_EQ(ahead.state, SafetyState::Stop);
  EXPECT_EQ(ahead.scale, 0.0);
  const SafetyVerdict back = check(g, {}, wall, forward(g, -1.0), 0, g.wheel_accel_max);
  EXPECT_EQ(back.state, SafetyState::Clear);  // backing away is how it gets free
  const SafetyVerdict turn = check(g, {}, wall, forward(g, 0, 1.0), 0, g.wheel_accel_max);
  EXPECT_EQ(turn.scale, 1.0);  // a rotation in place is not capped
}

TEST(Safety, ANearWallSlowsDownInTheZoneButDoesNotStop) {
  const robot::Geometry g = robot::load_preset("jackal");
  const SafetyVerdict v = check(g, {}, wall_at(0.254 + 0.45), forward(g, 2.0), 0.3, g.wheel_accel_max);
  EXPECT_EQ(v.state, SafetyState::Slowdown);
  EXPECT_NEAR(v.scale * 2.0, 0.3, 1e-9);  // slowdown_speed
}

TEST(Safety, ThePathIsTheArcNotTheHeading) {
  const robot::Geometry g = robot::load_preset("jackal");
  // A post ahead and to the left: straight on misses it, a left arc hits it.
  const std::vector<Vec2> post{{1.0, 0.6}};
  const double straight = free_arc_length(g.footprint, post, 0, 1, 3.0, 0.05);
  const double left = free_arc_length(g.footprint, post, 1.0, 1, 3.0, 0.05);
  EXPECT_TRUE(std::isinf(straight));
  EXPECT_LT(left, 1.0);
}

TEST(Safety, ScanPointsUseTheMountAndSkipInvalidReadings) {
  const std::vector<float> ranges{1.0f, 0.0f, 2.0f};
  const std::vector<bool> valid{true, false, true};
  const auto p = scan_points(ranges, valid, -M_PI / 2, M_PI / 2, {0.2, 0.1, 0.0});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].x(), 0.2, 1e-6);  // to the right
  EXPECT_NEAR(p[0].y(), -0.9, 1e-6);
  EXPECT_NEAR(p[1].x(), 0.2, 1e-6);  // to the left (beam 2 at +90 degrees)
  EXPECT_NEAR(p[1].y(), 2.1, 1e-6);
}

TEST(Safety, BadConfigurationsAreRefusedByName) {
  SafetyConfig c;
  c.stop_margin = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = {};
  c.laser.yaw = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(c), std::invalid_argument);
  Driver d(robot::load_preset("jackal"), 0.1);
  EXPECT_THROW(d.set_safety(c), std::invalid_argument);
}

// Closed loop: the driver drives at full speed at a wall from `gap` metres;
// each period the wall is re-seen from the integrated pose, a period late.
struct Approach {
  double closest = 1e9;  // smallest gap between the front and the wall seen (m)
  double final_speed = 1e9;
  bool slowed = false, stopped = false;
};
Approach approach(const std::string& preset, double gap, bool from_drive) {
  const robot::Geometry g = robot::load_preset(preset);
  double front = 0;
  for (const auto& v : g.footprint.polygon) front = std::max(front, v.x());
  if (g.footprint.is_circle()) front = g.footprint.radius;
  Driver d(g, 0.1);
  const double v_max = g.wheel_speed_max * g.wheel_radius;
  if (from_drive) d.start_drive({v_max, 0, 0, 30.0});
  double x = 0;  // travelled
  Approach a;
  for (int64_t k = 1; k < 3000; ++k) {
    const int64_t now = k * 10000;
    d.on_scan(wall_at(front + gap - x), now);
    if (!from_drive) d.on_command(forward(g, v_max), now);
    const PeriodOutput out = d.period(now, 0.01);
    a.slowed |= out.safety.state == SafetyState::Slowdown;
    a.stopped |= out.safety.state == SafetyState::Stop;
    const double v = robot::to_twist(g, out.motors).v;
    x += v * 0.01;
    a.closest = std::min(a.closest, gap - x);
    a.final_speed = v;
  }
  return a;
}

TEST(Safety, FullSpeedAtAWallStopsBeforeContactForEveryPresetAndSource) {
  for (const char* preset : {"jackal", "hibre2bis", "pioneer_pan"}) {
    for (bool from_drive : {false, true}) {
      SCOPED_TRACE(std::string(preset) + (from_drive ? " SetVelocity" : " input command"));
      const Approach a = approach(preset, 3.0, from_drive);
      EXPECT_TRUE(a.slowed);
      EXPECT_TRUE(a.stopped);
      EXPECT_EQ(a.final_speed, 0.0);
      EXPECT_GT(a.closest, 0.0);   // no contact
      EXPECT_LT(a.closest, 0.15);  // but it got close: the layer does not stop far off
    }
  }
}

TEST(Safety, WithoutARecentScanTheLayerIsInactive) {
  const robot::Geometry g = robot::load_preset("jackal");
  Driver d(g, 0.1);
  d.on_command(forward(g, 1.0), 10000);
  EXPECT_EQ(d.period(10000, 0.01).safety.state, SafetyState::Inactive);  // no scan yet
  d.on_scan(wall_at(0.3), 20000);
  d.on_command(forward(g, 1.0), 20000);
  EXPECT_EQ(d.period(20000, 0.01).safety.state, SafetyState::Stop);
  d.on_command(forward(g, 1.0), 20000 + 600000);
  EXPECT_EQ(d.period(20000 + 600000, 0.01).safety.state, SafetyState::Inactive);  // 0.6 s old
}

}  // namespace
}  // namespace hibre::base
