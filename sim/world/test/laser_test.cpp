// The laser model: beam geometry, no-hit flag, mounting offset, noise
// statistics and seeding, and exactness against per-beam raycasts.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "random_worlds.hpp"
#include "strict_yaml/error.hpp"
#include "world/laser.hpp"

namespace hibre::world {
namespace {

// A 10 m x 6 m room of 0.1 m thick walls: inner faces at x = +-5, y = +-3.
ObstacleMap room() {
  std::vector<std::vector<Vec2>> walls;
  walls.push_back(wall_rectangle(Vec2(-5.05, 3.05), Vec2(5.05, 3.05), 0.1));
  walls.push_back(wall_rectangle(Vec2(-5.05, -3.05), Vec2(5.05, -3.05), 0.1));
  walls.push_back(wall_rectangle(Vec2(5.05, -3.05), Vec2(5.05, 3.05), 0.1));
  walls.push_back(wall_rectangle(Vec2(-5.05, -3.05), Vec2(-5.05, 3.05), 0.1));
  return ObstacleMap({}, std::move(walls));
}

LaserConfig exact() {
  LaserConfig c;
  c.noise_std = 0;
  return c;
}

TEST(WorldLaser, LmsLikeBeamsInARoom) {
  Laser laser(exact());
  LaserScan scan;
  laser.scan(room(), {1, 0, 0}, scan);
  ASSERT_EQ(scan.ranges.size(), 361u);
  EXPECT_NEAR(scan.angle_min, -M_PI / 2, 1e-15);
  EXPECT_NEAR(scan.angle_step, M_PI / 360, 1e-15);  // 0.5 degree
  EXPECT_NEAR(scan.ranges[180], 4.0, 1e-12);        // straight ahead: x = 5
  EXPECT_NEAR(scan.ranges[0], 3.0, 1e-12);          // right (-y)
  EXPECT_NEAR(scan.ranges[360], 3.0, 1e-12);        // left (+y)
  // 45 degrees left: the wall x = 5 at 4 m ahead would be 4 sqrt(2) = 5.66 away,
  // y = 3 comes first at 3 sqrt(2) = 4.24.
  EXPECT_NEAR(scan.ranges[270], 3 * std::sqrt(2.0), 1e-12);
  for (int i = 0; i < 361; ++i) EXPECT_EQ(scan.hit[i], 1) << i;
}

TEST(WorldLaser, NoHitGivesMaxRangeAndFlag) {
  LaserConfig c = exact();
  c.max_range = 3.5;
  Laser laser(c);
  LaserScan scan;
  laser.scan(room(), {1, 0, 0}, scan);
  EXPECT_EQ(scan.hit[180], 0);  // the wall is 4 m away
  EXPECT_EQ(scan.ranges[180], 3.5);
  EXPECT_EQ(scan.hit[0], 1);
  laser.scan(ObstacleMap({}, {}), {0, 0, 0}, scan);
  for (int i = 0; i < 361; ++i) EXPECT_EQ(scan.hit[i], 0);
}

TEST(WorldLaser, MountingOffset) {
  LaserConfig c = exact();
  c.mount_x = 0.2;
  c.mount_y = 0.1;
  c.mount_yaw = M_PI / 2;  // looking to the robot's left
  Laser laser(c);
  LaserScan scan;
  // Robot at (1, 0) facing +y: the laser sits at (0.9, 0.2) and looks along -x.
  laser.scan(room(), {1, 0, M_PI / 2}, scan);
  EXPECT_NEAR(scan.ranges[180], 0.9 + 5, 1e-12);  // ahead: x = -5
  EXPECT_NEAR(scan.ranges[0], 3 - 0.2, 1e-12);    // its right is +y
  EXPECT_NEAR(scan.ranges[360], 3 + 0.2, 1e-12);
  EXPECT_LT((laser.origin({1, 0, M_PI / 2}) - Vec2(0.9, 0.2)).norm(), 1e-15);
}

TEST(WorldLaser, ScanEqualsPerBeamRaycasts) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-4.4, -0.1), y(0.1, 9.6), theta(-M_PI, M_PI);
  LaserConfig c = exact();
  c.mount_x = 0.15;
  Laser laser(c);
  LaserScan scan;
  std::vector<Vec2> dirs;
  for (int world = 0; world < 4; ++world) {
    const ObstacleMap map = testing::random_barn_map(rng, 0.2 + 0.05 * world);
    for (int i = 0; i < 100; ++i) {
      const robot::BasePose p{x(rng), y(rng), theta(rng)};
      laser.scan(map, p, scan);
      laser.directions(p, dirs);
      for (int k = 0; k < c.beams; ++k) {
        const double t = map.raycast_brute_force(laser.origin(p), dirs[k], c.max_range);
        ASSERT_EQ(scan.hit[k], t != kNoHit);
        ASSERT_EQ(scan.ranges[k], t != kNoHit ? t : c.max_range);
      }
    }
  }
}

TEST(WorldLaser, NoiseIsGaussianSeededAndBounded) {
  LaserConfig c;
  c.noise_std = 0.05;
  c.seed = 11;
  Laser a(c), b(c);
  c.seed = 12;
  Laser other(c);
  const ObstacleMap map = room();
  LaserScan sa, sb, so;
  double sum = 0, sum2 = 0;
  int n = 0;
  bool differs = false;
  for (int i = 0; i < 200; ++i) {
    a.scan(map, {1, 0, 0}, sa);
    b.scan(map, {1, 0, 0}, sb);
    other.scan(map, {1, 0, 0}, so);
    EXPECT_EQ(sa.ranges, sb.ranges);
    differs |= sa.ranges != so.ranges;
    const double e = sa.ranges[180] - 4.0;
    sum += e;
    sum2 += e * e;
    ++n;
    for (double r : sa.ranges) ASSERT_TRUE(r >= 0 && r <= c.max_range);
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0, 0.012);                 // 3 sigma of the mean: 3 * 0.05 / sqrt(200)
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.01);
}

TEST(WorldLaser, ConfigValidationAndYaml) {
  LaserConfig c;
  c.beams = 1;
  EXPECT_THROW(Laser{c}, std::invalid_argument);
  c = LaserConfig{};
  c.max_range = NAN;
  EXPECT_THROW(Laser{c}, std::invalid_argument);
  const LaserConfig y = laser_config_from_yaml(YAML::Load("{beams: 181, max_range: 30, noise_std: 0}"), "x.yaml");
  EXPECT_EQ(y.beams, 181);
  EXPECT_EQ(y.max_range, 30);
  try {
    laser_config_from_yaml(YAML::Load("beams: 361\nmax_rnge: 8\n"), "x.yaml");
    FAIL();
  } catch (const strict_yaml::Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("laser: unknown key 'max_rnge' (did you mean 'max_range'?)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(laser_config_from_yaml(YAML::Load("{noise_std: -1}"), "x.yaml"), strict_yaml::Error);
}

}  // namespace
}  // namespace hibre::world
