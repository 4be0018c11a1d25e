// The free-space memory and its planner, on hand-made maps and scans.
#include <gtest/gtest.h>

#include <cmath>

#include "avoid/planner.hpp"
#include "scan_builder.hpp"

namespace hibre::avoid {
namespace {

// A wall of marked cells from a to b (odometry frame), every 5 cm.
void wall(GridPlanner& g, Vec2 a, Vec2 b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
  for (int i = 0; i <= n; ++i) g.mark(a + (b - a) * (static_cast<double>(i) / n));
}

TEST(Planner, InTheOpenThePathIsTheStraightLine) {
  GridPlanner g;
  g.start({0, 0});
  ASSERT_TRUE(g.plan({0, 0}, {5, 0}));
  EXPECT_NEAR(g.path_length(), 5.0, 0.1);
  const auto c = g.carrot({0, 0}, 1.0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x(), 1.0, 0.1);
  EXPECT_NEAR(c->y(), 0.0, 0.1);
}

TEST(Planner, AWallWithAGapIsCrossedThroughTheGap) {
  GridPlanner g;
  g.start({0, 0});
  // A wall across x = 2 from y = -5 to 5 with a 1 m gap centred at y = 2.
  wall(g, {2, -5}, {2, 1.5});
  wall(g, {2, 2.5}, {2, 5});
  ASSERT_TRUE(g.plan({0, 0}, {4, 0}));
  bool through = false;
  for (const auto& p : g.path())
    if (std::abs(p.x() - 2) < 0.06) through = through || (p.y() > 1.6 && p.y() < 2.4);
  EXPECT_TRUE(through);
  // The way starts toward the gap, to the left of the straight line.
  const auto c = g.carrot({0, 0}, 1.0);
  ASSERT_TRUE(c);
  EXPECT_GT(std::atan2(c->y(), c->x()), 0.3);
  EXPECT_GT(g.path_length(), 4.0 + 1.0);
  EXPECT_NEAR(g.remaining({0, 0}), g.path_length(), 1e-9);
}

TEST(Planner, OutOfAUThatFacesTheGoalTheWayLeadsBackFirst) {
  GridPlanner g;
  g.start({0, 0});
  // The robot at the bottom of a U open toward -x; the goal beyond its bottom.
  wall(g, {-1.5, 1}, {1, 1});
  wall(g, {-1.5, -1}, {1, -1});
  wall(g, {1, -1}, {1, 1});
  ASSERT_TRUE(g.plan({0, 0}, {3, 0}));
  const auto c = g.carrot({0, 0}, 1.0);
  ASSERT_TRUE(c);
  EXPECT_LT(c->x(), -0.5);  // away from the goal, toward the U's mouth
  // Never through a wall's cell.
  for (const auto& p : g.path()) EXPECT_FALSE(g.occupied(p));
}

TEST(Planner, AGoalWalledOffHasNoPath) {
  GridPlanner g;
  g.start({0, 0});
  wall(g, {2, -1}, {4, -1});
  wall(g, {2, 1}, {4, 1});
  wall(g, {2, -1}, {2, 1});
  wall(g, {4, -1}, {4, 1});
  EXPECT_FALSE(g.plan({0, 0}, {3, 0}));
  EXPECT_TRUE(g.path().empty());
  EXPECT_FALSE(g.plan({0, 0}, {100, 0}));  // outside the grid
}

TEST(Planner, AScanMarksItsHitsAndClearsTheWayToThem) {
  GridPlanner g;
  test::ScanBuilder s;
  s.wall_across(3.0);
  BeamTable beams;
  std::vector<Vec2> pts;
  const LaserMount mount{0.12, 0, 0};
  scan_points(s.view(), mount, beams, pts);
  g.add_scan({0, 0, 0}, s.view(), mount, beams);
  EXPECT_TRUE(g.occupied({3.12, 0}));
  EXPECT_TRUE(g.occupied({3.12, 1.0}));
  EXPECT_FALSE(g.occupied({1.5, 0}));
  // A wall seen once is forgotten only after several scans say the cell is free.
  GridPlanner h;
  h.start({0, 0});
  h.mark({2.05, 0.05});
  test::ScanBuilder open;  // nothing within 8 m
  scan_points(open.view(), mount, beams, pts);
  h.add_scan({0, 0, 0}, open.view(), mount, beams);
  EXPECT_TRUE(h.occupied({2.05, 0.05}));
  for (int i = 0; i < 6; ++i) h.add_scan({0, 0, 0}, open.view(), mount, beams);
  EXPECT_FALSE(h.occupied({2.05, 0.05}));
}

TEST(Planner, ThePathKeepsToTheMiddleOfAPassage) {
  GridPlanner g;
  g.start({0, 0});
  // A 1 m corridor from x = 0 to 4 between y = -0.5 and y = 0.5.
  wall(g, {0, -0.5}, {4, -0.5});
  wall(g, {0, 0.5}, {4, 0.5});
  ASSERT_TRUE(g.plan({0.2, 0.2}, {3.8, 0.2}));
  for (const auto& p : g.path()) {
    if (p.x() > 1 && p.x() < 3) {
      EXPECT_LT(std::abs(p.y()), 0.11);
    }
  }
}

TEST(Planner, AGapNarrowerThanTheBodyIsPricedAboveAWayRound) {
  // The avoid core prices cells within the body's half width of an obstacle
  // as lethal: a 0.3 m gap on the straight line loses to a 1 m gap 2 m aside
  // for a 0.43 m wide robot, and wins once lethal is below its half-width.
  PlannerConfig wide;
  wide.lethal = 0.215;
  wide.near = 0.515;
  PlannerConfig thin;
  thin.lethal = 0.05;
  thin.near = 0.1;
  for (const bool body : {true, false}) {
    GridPlanner g(body ? wide : thin);
    g.start({0, 0});
    wall(g, {2, -5}, {2, -0.15});
    wall(g, {2, 0.15}, {2, 1.5});
    wall(g, {2, 2.5}, {2, 5});
    ASSERT_TRUE(g.plan({0, 0}, {4, 0}));
    double y_at_wall = 0;
    for (const auto& p : g.path())
      if (std::abs(p.x() - 2) < 0.06) y_at_wall = p.y();
    if (body) {
      EXPECT_GT(y_at_wall, 1.6) << "through the wide gap";
    } else {
      EXPECT_LT(std::abs(y_at_wall), 0.15) << "through the narrow gap";
    }
  }
}

TEST(Planner, CostsKeptUpToDateScanByScanAreThoseOfAWholeInflation) {
  // The grid's costs are updated around the cells that flip, scan by scan;
  // they must be what inflating the whole grid gives. Scans of random ranges
  // from a moving pose make cells flip both ways (hit, then passed).
  PlannerConfig pc;
  pc.size = 12;
  pc.lethal = 0.215;
  pc.near = 0.515;
  GridPlanner kept(pc), whole(pc);
  const LaserMount mount{0.12, 0, 0};
  BeamTable beams;
  std::vector<Vec2> pts;
  uint32_t seed = 12345;
  const auto uniform = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1u << 24);
  };
  int freed = 0;
  std::vector<Vec2> was_occupied;
  for (int k = 0; k < 80; ++k) {
    test::ScanBuilder s;
    for (size_t b = 0; b < s.ranges.size(); ++b) {
      const double u = uniform();
      s.ranges[b] = u < 0.15 ? 8.0f : static_cast<float>(0.4 + 5.0 * uniform());
      s.valid[b] = u > 0.97 ? 0 : 1;
    }
    const robot::BasePose pose{0.04 * k, 0.5 * std::sin(0.1 * k), 0.07 * k};
    scan_points(s.view(), mount, beams, pts);
    kept.add_scan(pose, s.view(), mount, beams);
    whole.add_scan(pose, s.view(), mount, beams);
    kept.costs();  // inflated at the first scan, updated around the flips at each later one
    for (const auto& p : was_occupied) freed += !kept.occupied(p);
    was_occupied.clear();
    for (double x = -6; x < 6; x += 0.1)
      for (double y = -6; y < 6; y += 0.1)
        if (kept.occupied({x + 0.05, y + 0.05})) was_occupied.emplace_back(x + 0.05, y + 0.05);
  }
  EXPECT_GT(freed, 0);  // cells were freed, not only raised
  EXPECT_GT(was_occupied.size(), 100u);
  EXPECT_EQ(kept.costs(), whole.costs());
}

}  // namespace
}  // namespace hibre::avoid
