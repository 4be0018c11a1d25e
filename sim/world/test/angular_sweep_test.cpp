// A whole scan cast at once equals, beam for beam and bit for bit, the
// single-ray raycast (itself equal to brute force).
#include <random>

#include <gtest/gtest.h>

#include "random_worlds.hpp"
#include "world/angular_sweep.hpp"

namespace hibre::world {
namespace {

TEST(WorldFastAtan2, WithinItsErrorBound) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng), x = u(rng);
    worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  }
  for (double a = -M_PI; a <= M_PI; a += M_PI / 4) {  // axes and diagonals
    worst = std::max(worst, std::abs(fast_atan2(std::sin(a), std::cos(a)) - std::atan2(std::sin(a), std::cos(a))));
  }
  EXPECT_LT(worst, 2e-8);
  EXPECT_EQ(fast_atan2(0, 0), 0);
}

// Casts a fan and compares each beam with map.raycast and brute force.
void expect_fan_equals_rays(const ObstacleMap& map, const Vec2& origin, double first, double fov, int beams,
                            double max_range, AngularSweep& sweep) {
  std::vector<Vec2> dirs(beams);
  const double step = beams > 1 ? fov / (beams - 1) : 0;
  for (int k = 0; k < beams; ++k) dirs[k] = Vec2(std::cos(first + k * step), std::sin(first + k * step));
  Fan fan;
  fan.origin = origin;
  fan.first_angle = first;
  fan.step = step;
  fan.beams = beams;
  fan.dirs = dirs.data();
  fan.max_range = max_range;
  std::vector<double> ranges(beams);
  sweep.cast(map, fan, ranges.data());
  for (int k = 0; k < beams; ++k) {
    const double ray = map.raycast(origin, dirs[k], max_range);
    ASSERT_EQ(ranges[k], ray) << "beam " << k << " of " << beams << " from (" << origin.transpose() << ") first "
                              << first << " fov " << fov;
    ASSERT_EQ(ray, map.raycast_brute_force(origin, dirs[k], max_range));
  }
}

TEST(WorldAngularSweep, EqualsRaysInRandomBarnWorlds) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> x(-5, 0.5), y(-0.5, 10.5), angle(-10, 10);
  AngularSweep sweep;  // reused across worlds and fans, as a Laser does
  for (int world = 0; world < 10; ++world) {
    const ObstacleMap map = testing::random_barn_map(rng, 0.05 + 0.05 * world);
    for (int scan = 0; scan < 200; ++scan) {
      // Origins anywhere, inside cylinders and outside the world included.
      expect_fan_equals_rays(map, Vec2(x(rng), y(rng)), angle(rng), M_PI, 361, 8.0, sweep);
    }
  }
}

TEST(WorldAngularSweep, EqualsRaysForOtherFansAndMixedShapes) {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> pos(-11, 11), angle(-4, 4);
  AngularSweep sweep;
  const struct {
    double fov;
    int beams;
    double max_range;
  } fans[] = {{2 * M_PI, 720, 8}, {2 * M_PI - 0.01, 100, 30}, {1.5 * M_PI, 541, 12}, {0.3, 31, 5}, {1.0, 1, 8}};
  for (int world = 0; world < 6; ++world) {
    const ObstacleMap map = testing::random_mixed_map(rng, 30 + 20 * world);
    for (const auto& f : fans) {
      for (int scan = 0; scan < 40; ++scan) {
        expect_fan_equals_rays(map, Vec2(pos(rng), pos(rng)), angle(rng), f.fov, f.beams, f.max_range, sweep);
      }
    }
  }
}

TEST(WorldAngularSweep, OriginOnAnEdgeLineAndAtACorner) {
  // A square and a long wall; origins on their edges' lines and corners.
  const ObstacleMap map({Circle{Vec2(3, 3), 0.5}},
                        {{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{-5, -1}, {5, -1}, {5, -0.9}, {-5, -0.9}}});
  AngularSweep sweep;
  for (const Vec2& o : {Vec2(-1, 0), Vec2(0, 0), Vec2(2, 2), Vec2(1, 0), Vec2(-6, -1), Vec2(3, 2.5), Vec2(3, 3)}) {
    for (double first : {-M_PI, -M_PI / 2, 0.0, 0.1234}) expect_fan_equals_rays(map, o, first, M_PI, 361, 8, sweep);
  }
}

}  // namespace
}  // namespace hibre::world
