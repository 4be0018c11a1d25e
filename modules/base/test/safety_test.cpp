// The safety layer's core on plain data: the sweep of the footprint along the
// commanded arc, the cap, and the driver braking before a wall in closed loop
// (the points re-seen from the integrated pose every period, as the laser
// would), for each preset, at full speed.
#include "base/safety.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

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

// The sweep as first written: every point's distance at every step. The
// sweep skips the distances of points too far to block; its verdict must be
// this one, bit for bit (the base's posters and commands depend on it).
double every_distance_sweep(const robot::Footprint& fp, const std::vector<Vec2>& points,
                            double curvature, int direction, double horizon, double margin) {
  const double reach = fp.bounding_radius();
  const double ds = std::min(0.02, margin / (2 * (1 + std::abs(curvature) * reach)));
  std::vector<Vec2> near;
  std::vector<double> last;
  for (const Vec2& p : points) {
    if (p.norm() > horizon + reach + margin) continue;
    near.push_back(p);
    last.push_back(footprint_distance(fp, p));
  }
  if (near.empty()) return std::numeric_limits<double>::infinity();
  for (int i = 1; i <= static_cast<int>(std::ceil(horizon / ds)); ++i)
    for (size_t k = 0; k < near.size(); ++k) {
      const double d = footprint_distance(fp, in_swept_frame(near[k], curvature, direction * i * ds));
      if (d < margin && d < last[k]) return (i - 1) * ds;
      last[k] = d;
    }
  return std::numeric_limits<double>::infinity();
}

TEST(Safety, TheSweepIsTheEveryDistanceSweepBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  robot::Footprint circle;
  circle.radius = 0.3;
  std::vector<robot::Footprint> footprints{circle};
  for (const char* preset : {"jackal", "hibre2bis", "pioneer_pan"})
    footprints.push_back(robot::load_preset(preset).footprint);
  int blocked = 0, free = 0;
  for (const robot::Footprint& fp : footprints)
    for (int trial = 0; trial < 150; ++trial) {
      // Clutter at random around the robot, some of it within the margin
      // or inside the footprint; arcs from straight to tight, both ways.
      std::vector<Vec2> points;
      const int n = 1 + trial % 40;
      const double spread = 0.3 + 1.5 * std::abs(u(rng));
      for (int k = 0; k < n; ++k) points.emplace_back(spread * u(rng), spread * u(rng));
      const double curvature = trial % 5 == 0 ? 0.0 : 4 * u(rng);
      const int direction = trial % 2 == 0 ? 1 : -1;
      const double horizon = 0.1 + std::abs(u(rng)), margin = 0.02 + 0.1 * std::abs(u(rng));
      const double want = every_distance_sweep(fp, points, curvature, direction, horizon, margin);
      const double got = free_arc_length(fp, points, curvature, direction, horizon, margin);
      EXPECT_TRUE(got == want || (std::isinf(got) && std::isinf(want)))
          << "trial " << trial << ": " << got << " vs " << want;
      (std::isinf(want) ? free : blocked)++;
    }
  EXPECT_GT(blocked, 100);  // both outcomes are exercised
  EXPECT_GT(free, 100);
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
