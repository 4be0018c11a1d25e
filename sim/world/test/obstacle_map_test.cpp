// The grid-accelerated raycast: known answers, and equality with brute force
// on random rays in random worlds.
#include <random>

#include <gtest/gtest.h>

#include "random_worlds.hpp"
#include "world/obstacle_map.hpp"

namespace hibre::world {
namespace {

const Vec2 kX(1, 0), kY(0, 1);

ObstacleMap square_and_circle() {
  // A unit square [1, 2] x [-0.5, 0.5] and a circle of radius 1 at (0, 5).
  return ObstacleMap({Circle{Vec2(0, 5), 1}}, {{{1, -0.5}, {2, -0.5}, {2, 0.5}, {1, 0.5}}}, 0.25);
}

TEST(WorldObstacleMap, KnownAnswersThroughTheGrid) {
  const ObstacleMap map = square_and_circle();
  for (bool grid : {true, false}) {
    auto cast = [&](Vec2 o, Vec2 d, double max) {
      return grid ? map.raycast(o, d, max) : map.raycast_brute_force(o, d, max);
    };
    EXPECT_DOUBLE_EQ(cast(Vec2(0, 0), kX, 8), 1);          // the square's near face
    EXPECT_DOUBLE_EQ(cast(Vec2(1.5, 0), kX, 8), 0.5);      // from inside: its far face
    EXPECT_DOUBLE_EQ(cast(Vec2(0, 0.5), kX, 8), 1);        // grazing its top: the corner
    EXPECT_EQ(cast(Vec2(0, 0.5000001), kX, 8), kNoHit);    // just above: nothing
    EXPECT_DOUBLE_EQ(cast(Vec2(0, 0), kY, 8), 4);          // the circle
    EXPECT_EQ(cast(Vec2(0, 0), kY, 3.9), kNoHit);          // beyond max range
    EXPECT_DOUBLE_EQ(cast(Vec2(0, 0), kY, 4), 4);          // exactly at max range
    EXPECT_EQ(cast(Vec2(0, 0), -kX, 8), kNoHit);           // both behind
    EXPECT_DOUBLE_EQ(cast(Vec2(0, 5), kY, 8), 1);          // from the circle's centre
    EXPECT_DOUBLE_EQ(cast(Vec2(-30, 0), kX, 40), 31);      // from far outside the grid
    EXPECT_EQ(cast(Vec2(-30, 0), -kX, 40), kNoHit);
  }
}

TEST(WorldObstacleMap, EmptyWorldHitsNothing) {
  const ObstacleMap map({}, {});
  EXPECT_EQ(map.raycast(Vec2(0, 0), kX, 8), kNoHit);
}

void expect_grid_equals_brute_force(const ObstacleMap& map, std::mt19937& rng, const Vec2& lo,
                                    const Vec2& hi, int rays) {
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), angle(-M_PI, M_PI),
      range(0.5, 12);
  for (int i = 0; i < rays; ++i) {
    const Vec2 o(ux(rng), uy(rng));
    double a = angle(rng);
    if (i % 10 == 0) a = (i / 10 % 4) * M_PI / 2;  // axis-aligned rays walk cell borders
    const Vec2 d(std::cos(a), std::sin(a));
    const double max = range(rng);
    const double grid = map.raycast(o, d, max), brute = map.raycast_brute_force(o, d, max);
    ASSERT_EQ(grid, brute) << "ray " << i << " from (" << o.transpose() << ") angle " << a << " max " << max;
  }
}

TEST(WorldObstacleMap, GridEqualsBruteForceInRandomBarnWorlds) {
  std::mt19937 rng(2718);
  for (int world = 0; world < 12; ++world) {
    // Several densities and cell sizes, aligned with BARN's lattice or not.
    const double cell = std::array<double, 4>{0, 0.15, 0.2, 0.41}[world % 4];
    const ObstacleMap map = testing::random_barn_map(rng, 0.05 + 0.04 * world, cell);
    expect_grid_equals_brute_force(map, rng, Vec2(-6, -1), Vec2(1.5, 11), 5000);
  }
}

TEST(WorldObstacleMap, GridEqualsBruteForceWithWallsAndPolygons) {
  std::mt19937 rng(31415);
  for (int world = 0; world < 8; ++world) {
    const ObstacleMap map = testing::random_mixed_map(rng, 20 + 15 * world);
    expect_grid_equals_brute_force(map, rng, Vec2(-12, -12), Vec2(12, 12), 5000);
  }
}

}  // namespace
}  // namespace hibre::world
