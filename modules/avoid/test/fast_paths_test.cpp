// The avoid step's shortcuts (a coarse bearing for candidate ranges, points
// skipped that cannot matter) give what the plain computation gives, bit for
// bit: each is checked here against the plain one on random scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "avoid/coarse_angle.hpp"
#include "avoid/field.hpp"
#include "avoid/points.hpp"

namespace hibre::avoid {
namespace {

TEST(CoarseAngle, ErrorStaysWithinItsBound) {
  double worst = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double a = -M_PI + 2 * M_PI * i / 200000;
    for (double r : {1e-6, 0.3, 7.0}) {
      const double y = r * std::sin(a), x = r * std::cos(a);
      worst = std::max(worst, std::abs(std::remainder(coarse_atan2(y, x) - std::atan2(y, x), 2 * M_PI)));
    }
  }
  EXPECT_LT(worst, kCoarseAtan2Error);
  EXPECT_GT(worst, 0.1 * kCoarseAtan2Error);  // the bound is not loose by orders of magnitude
  EXPECT_EQ(coarse_atan2(0, 0), 0);
  EXPECT_NEAR(coarse_atan2(0, -1), M_PI, kCoarseAtan2Error);
}

// Points anywhere, many of them near the disc's radius, the lookahead's
// reach and the bins' edges: where a candidate range could miss a heading.
std::vector<Vec2> scene(std::mt19937& rng, double radius, double reach, int n) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), u(0, 1);
  std::vector<Vec2> pts;
  for (int i = 0; i < n; ++i) {
    const double pick = u(rng);
    const double d = pick < 0.3 ? radius * (0.98 + 0.04 * u(rng)) : pick < 0.4 ? reach * (0.99 + 0.02 * u(rng))
                                                                              : (reach + 0.5) * u(rng);
    const double a = angle(rng);
    pts.emplace_back(d * std::cos(a), d * std::sin(a));
  }
  return pts;
}

TEST(AvoidFastPaths, OpenDistancesAreThoseOfEveryHeadingTried) {
  std::mt19937 rng(7);
  for (int directions : {8, 36, 72, 720}) {
    for (double radius : {0.05, 0.25, 0.6}) {
      for (int trial = 0; trial < 20; ++trial) {
        const double max_distance = 1.5;
        const auto pts = scene(rng, radius, max_distance + radius, 60);
        std::vector<double> open;
        open_distances(pts, radius, directions, max_distance, open);
        // Every heading against every point, with the exact formula.
        for (int k = 0; k < directions; ++k) {
          const Vec2 u(std::cos(direction_angle(k, directions)), std::sin(direction_angle(k, directions)));
          double want = max_distance;
          for (const auto& p : pts) {
            if (p.norm() > max_distance + radius) continue;
            const double along = u.dot(p), across = u.x() * p.y() - u.y() * p.x();
            if (along <= 0 || std::abs(across) >= radius) continue;
            want = std::min(want, std::max(0.0, along - std::sqrt(radius * radius - across * across)));
          }
          ASSERT_EQ(open[static_cast<size_t>(k)], want) << directions << " headings, R " << radius << ", k " << k;
        }
      }
    }
  }
}

TEST(AvoidFastPaths, TheFieldSkipsOnlyPointsThatChangeNothing) {
  robot::Footprint f;
  f.polygon = {{-0.25, -0.2}, {0.3, -0.2}, {0.3, 0.2}, {-0.25, 0.2}};
  const Outline outline(f);
  Config c;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const auto pts = scene(rng, outline.bounding_radius() + c.influence_distance, 3.0, 80);
    const Repulsion r = repulsion(pts, outline, c, trial % 2 ? M_PI : 0.0);
    // The plain way: every point's distance; the force from those within
    // the influence distance only, in their order.
    double nearest = 1e18;
    Vec2 nearest_point(0, 0);
    std::vector<Vec2> within;
    for (const auto& p : pts) {
      const double d = outline.distance(p);
      if (d < nearest) nearest = d, nearest_point = p;
      if (d < c.influence_distance) within.push_back(p);
    }
    EXPECT_EQ(r.nearest, nearest);
    EXPECT_EQ(r.nearest_point, nearest_point);
    EXPECT_EQ(r.nearest_bearing, std::atan2(nearest_point.y(), nearest_point.x()));
    const Repulsion near = repulsion(within, outline, c, trial % 2 ? M_PI : 0.0);
    EXPECT_EQ(r.force, near.force);
    EXPECT_EQ(r.any, !within.empty());
  }
}

TEST(AvoidFastPaths, TheMemoryDropsExactlyThePointsInTheFieldOfView) {
  // Remembered points at bearings around the field of view's edges and the
  // wrap at +-pi, down to a hair from them: kept exactly where the bearing
  // (remainder(atan2 - yaw, 2 pi)) lies outside [fov_min, fov_max].
  for (double yaw : {0.0, 0.3, -2.9}) {
    const LaserMount mount{0.1, -0.05, yaw};
    const double fov_min = -M_PI / 2, fov_max = M_PI / 2;
    std::vector<Vec2> pts;
    size_t outside = 0;
    int i = 0;
    for (double edge : {fov_min, fov_max, M_PI, -M_PI, 0.0}) {
      for (double off : {-0.3, -2e-3, -1e-3, -2e-5, -1e-9, 0.0, 1e-9, 2e-5, 1e-3, 2e-3, 0.3}) {
        // One point per 4 cm cell of the memory: a radius per point.
        const double r = 0.2 + 0.07 * i++, a = edge + off + yaw;
        const Vec2 p(mount.x + r * std::cos(a), mount.y + r * std::sin(a));
        const Vec2 l = p - Vec2(mount.x, mount.y);
        const double bearing = std::remainder(std::atan2(l.y(), l.x()) - yaw, 2 * M_PI);
        outside += !(bearing >= fov_min && bearing <= fov_max);
        pts.push_back(p);
      }
    }
    PointMemory memory;
    const robot::BasePose odom{0, 0, 0};
    memory.update(odom, pts, mount, fov_min, fov_max, 10.0, 1000);
    ASSERT_EQ(memory.size(), pts.size());
    memory.update(odom, {}, mount, fov_min, fov_max, 10.0, 1000);
    EXPECT_EQ(memory.size(), outside) << "yaw " << yaw;
  }
}

}  // namespace
}  // namespace hibre::avoid
