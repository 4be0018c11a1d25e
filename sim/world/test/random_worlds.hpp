#pragma once
// Random worlds for the tests: BARN-like grids of cylinders, and mixes of
// circles, walls and polygons.
#include <random>
#include <vector>

#include "world/barn.hpp"
#include "world/obstacle_map.hpp"

namespace hibre::world::testing {

// A BARN grid with each inner cell occupied with probability `density`,
// plus the containment cylinders.
inline ObstacleMap random_barn_map(std::mt19937& rng, double density, double cell_size = 0) {
  std::bernoulli_distribution occupied(density);
  BarnGrid g;
  for (int r = 0; r < kBarnSize; ++r) {
    for (int c = 0; c < kBarnSize; ++c) g.occupied[r][c] = r == 0 || r == kBarnSize - 1 || occupied(rng);
  }
  std::vector<Circle> circles;
  for (const auto& p : barn_cylinder_centres(g)) circles.push_back({p, kBarnRadius});
  for (const auto& p : barn_containment_centres()) circles.push_back({p, kBarnRadius});
  return ObstacleMap(std::move(circles), {}, cell_size);
}

// Circles, wall rectangles and convex polygons scattered in [-10, 10]^2.
inline ObstacleMap random_mixed_map(std::mt19937& rng, int shapes) {
  std::uniform_real_distribution<double> pos(-10, 10), size(0.05, 1.5), angle(-M_PI, M_PI);
  std::vector<Circle> circles;
  std::vector<std::vector<Vec2>> polygons;
  for (int i = 0; i < shapes; ++i) {
    const Vec2 c(pos(rng), pos(rng));
    switch (i % 3) {
      case 0: circles.push_back({c, size(rng)}); break;
      case 1: {
        const double a = angle(rng), len = 4 * size(rng);
        polygons.push_back(wall_rectangle(c, c + len * Vec2(std::cos(a), std::sin(a)), 0.1 * size(rng)));
        break;
      }
      default: {
        // A convex polygon: points on a circle at increasing angles.
        std::vector<Vec2> p;
        const int n = 3 + i % 5;
        const double r = size(rng), a0 = angle(rng);
        for (int k = 0; k < n; ++k) {
          const double a = a0 + 2 * M_PI * k / n;
          p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
        }
        polygons.push_back(p);
      }
    }
  }
  return ObstacleMap(std::move(circles), std::move(polygons));
}

}  // namespace hibre::world::testing
