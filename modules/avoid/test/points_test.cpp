// Scan points in the base frame, the footprint's distances, the point memory.
#include <gtest/gtest.h>

#include <cmath>

#include "avoid/points.hpp"
#include "scan_builder.hpp"

namespace hibre::avoid {
namespace {

robot::Footprint rectangle() {
  robot::Footprint f;
  f.polygon = {{-0.25, -0.2}, {0.25, -0.2}, {0.25, 0.2}, {-0.25, 0.2}};
  return f;
}

TEST(AvoidPoints, ScanPointsAreInTheBaseFrameAndSkipInvalidAndEmptyBeams) {
  test::ScanBuilder s;
  s.point(2, 0).point(0, 1);
  s.ranges[10] = 1.0f;
  s.valid[10] = 0;  // flagged invalid by the sick driver
  std::vector<Vec2> pts;
  scan_points(s.view(), {0.1, 0, 0}, pts);
  ASSERT_EQ(pts.size(), 2u);  // beams at range_max are no obstacles
  EXPECT_NEAR(pts[0].x(), 2.1, 1e-6);  // beam order: right to left
  EXPECT_NEAR(pts[0].y(), 0, 1e-6);
  EXPECT_NEAR(pts[1].x(), 0.1, 1e-6);
  EXPECT_NEAR(pts[1].y(), 1, 1e-6);
  pts.clear();
  scan_points(s.view(), {0, 0, M_PI / 2}, pts);  // a laser looking left
  EXPECT_NEAR(pts[0].x(), 0, 1e-6);
  EXPECT_NEAR(pts[0].y(), 2, 1e-6);
}

TEST(AvoidPoints, UnusableScanThrows) {
  test::ScanBuilder s;
  ScanView v = s.view();
  v.angle_increment = NAN;
  std::vector<Vec2> pts;
  EXPECT_THROW(scan_points(v, {}, pts), std::invalid_argument);
  v = s.view();
  v.range_max = 0;
  EXPECT_THROW(scan_points(v, {}, pts), std::invalid_argument);
  v = s.view();
  v.ranges = nullptr;
  EXPECT_THROW(scan_points(v, {}, pts), std::invalid_argument);
}

TEST(AvoidPoints, OutlineDistances) {
  const Outline o(rectangle());
  Vec2 away;
  EXPECT_DOUBLE_EQ(o.distance({1, 0}, &away), 0.75);
  EXPECT_NEAR(away.x(), 1, 1e-12);
  EXPECT_DOUBLE_EQ(o.distance({0, -1}, &away), 0.8);
  EXPECT_NEAR(away.y(), -1, 1e-12);
  EXPECT_NEAR(o.distance({0.55, 0.6}), std::hypot(0.3, 0.4), 1e-12);  // off a corner
  EXPECT_EQ(o.distance({0.1, 0.1}), 0.0);  // inside
  EXPECT_NEAR(o.bounding_radius(), std::hypot(0.25, 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(o.half_width(), 0.2);
  robot::Footprint c;
  c.radius = 0.3;
  EXPECT_DOUBLE_EQ(Outline(c).distance({0, 1}), 0.7);
}

TEST(AvoidPoints, MemoryKeepsWhatTheLaserNoLongerSees) {
  PointMemory m;
  const std::vector<Vec2> seen = {{0.5, 0.3}, {3.0, 0.0}};
  m.update({0, 0, 0}, seen, {}, -M_PI / 2, M_PI / 2, 1.2, 100);
  EXPECT_EQ(m.size(), 1u);  // (3, 0) is beyond the memory's radius
  std::vector<Vec2> out;
  m.recalled({0, 0, 0}, out);
  EXPECT_TRUE(out.empty());  // the latest scan has it already
  // The robot turns right by 90 degrees: the point is now behind its left, out of view.
  m.update({0, 0, -M_PI / 2}, {}, {}, -M_PI / 2, M_PI / 2, 1.2, 100);
  out.clear();
  m.recalled({0, 0, -M_PI / 2}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x(), -0.3, 1e-12);
  EXPECT_NEAR(out[0].y(), 0.5, 1e-12);
  // Turning back, the laser sees that place again and, with nothing there, forgets it.
  m.update({0, 0, 0}, {}, {}, -M_PI / 2, M_PI / 2, 1.2, 100);
  EXPECT_EQ(m.size(), 0u);
}

}  // namespace
}  // namespace hibre::avoid
