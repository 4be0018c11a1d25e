// Footprint collisions and clearance: hand-worked cases, and the grid-based
// collision test against the clearance computed over every obstacle.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "random_worlds.hpp"
#include "world/collision.hpp"

namespace hibre::world {
namespace {

robot::Footprint circle(double r) {
  robot::Footprint f;
  f.radius = r;
  return f;
}

robot::Footprint unit_square() {  // 1 m x 1 m centred on C
  robot::Footprint f;
  f.polygon = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  return f;
}

TEST(WorldCollision, CircleFootprintAgainstCircle) {
  const ObstacleMap map({Circle{Vec2(2, 0), 0.5}}, {});
  EXPECT_NEAR(clearance(map, circle(0.5), {0, 0, 0}).distance, 1.0, 1e-12);
  EXPECT_FALSE(collides(map, circle(0.5), {0, 0, 0}));
  EXPECT_TRUE(collides(map, circle(0.5), {1.0, 0, 0}));       // touching counts
  EXPECT_FALSE(collides(map, circle(0.5), {0.999, 0, 0}));
  EXPECT_TRUE(collides(map, circle(0.5), {1.5, 0.1, 0}));
  EXPECT_EQ(clearance(map, circle(0.5), {1.5, 0.1, 0}).distance, 0);
}

TEST(WorldCollision, SquareFootprintRotates) {
  const ObstacleMap map({Circle{Vec2(2, 0), 0.5}}, {});
  // Facing +x, the square's front face is at x = 0.5: clearance 2 - 0.5 - 0.5.
  EXPECT_NEAR(clearance(map, unit_square(), {0, 0, 0}).distance, 1.0, 1e-12);
  // Turned 45 degrees, its corner reaches x = sqrt(2)/2.
  EXPECT_NEAR(clearance(map, unit_square(), {0, 0, M_PI / 4}).distance, 1.5 - std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(collides(map, unit_square(), {0.9, 0, 0}));  // face at 1.4, circle from 1.5
  EXPECT_TRUE(collides(map, unit_square(), {0.9, 0, M_PI / 4}));  // corner at 1.607
}

TEST(WorldCollision, PolygonsInsideAndAround) {
  // A large square obstacle, and a small one.
  const std::vector<Vec2> big{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  const std::vector<Vec2> small{{5, 5}, {5.1, 5}, {5.1, 5.1}, {5, 5.1}};
  const ObstacleMap inside_big({}, {big}, 0.5);
  EXPECT_TRUE(collides(inside_big, circle(0.3), {0, 0, 0}));      // wholly inside, far from any edge
  EXPECT_TRUE(collides(inside_big, unit_square(), {0, 0, 1.0}));
  EXPECT_FALSE(collides(inside_big, circle(0.3), {0, 11, 0}));
  EXPECT_NEAR(clearance(inside_big, circle(0.3), {0, 11, 0}).distance, 0.7, 1e-12);
  const ObstacleMap tiny({}, {small});
  EXPECT_TRUE(collides(tiny, unit_square(), {5.05, 5.05, 0.3}));  // the obstacle inside the robot
  EXPECT_TRUE(collides(tiny, circle(1.0), {5.05, 5.05, 0}));
  EXPECT_NEAR(clearance(tiny, unit_square(), {3.5, 5.05, 0}).distance, 1.0, 1e-12);
  const auto c = clearance(tiny, unit_square(), {3.5, 5.05, 0});
  ASSERT_TRUE(c.nearest.has_value());
  EXPECT_EQ(c.nearest->kind, ObstacleRef::Kind::polygon);
  EXPECT_EQ(c.nearest->index, 0);
}

TEST(WorldCollision, NoObstacles) {
  const ObstacleMap empty({}, {});
  EXPECT_FALSE(collides(empty, unit_square(), {0, 0, 0}));
  EXPECT_EQ(clearance(empty, unit_square(), {0, 0, 0}).distance, kNoHit);
}

TEST(WorldCollision, GridTestAgreesWithClearanceOverAllObstacles) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> x(-4.6, 0.1), y(-0.1, 9.7), theta(-M_PI, M_PI);
  robot::Footprint jackal;  // a BARN-sized rectangle
  jackal.polygon = {{-0.25, -0.22}, {0.26, -0.22}, {0.26, 0.22}, {-0.25, 0.22}};
  int collisions = 0, free = 0;
  for (int world = 0; world < 5; ++world) {
    const ObstacleMap barn = testing::random_barn_map(rng, 0.1 + 0.05 * world);
    const ObstacleMap mixed = testing::random_mixed_map(rng, 60);
    for (const ObstacleMap* map : {&barn, &mixed}) {
      for (int i = 0; i < 1000; ++i) {
        const robot::BasePose p{x(rng), y(rng), theta(rng)};
        for (const auto& f : {jackal, circle(0.2)}) {
          const bool hit = collides(*map, f, p);
          ASSERT_EQ(hit, clearance(*map, f, p).distance == 0) << "pose " << p.x << " " << p.y << " " << p.theta;
          (hit ? collisions : free)++;
        }
      }
    }
  }
  // Both outcomes were exercised.
  EXPECT_GT(collisions, 1000);
  EXPECT_GT(free, 1000);
}

}  // namespace
}  // namespace hibre::world
