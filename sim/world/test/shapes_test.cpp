// Rays, distances and polygons against hand-worked answers.
#include <cmath>

#include <gtest/gtest.h>

#include "world/shapes.hpp"

namespace hibre::world {
namespace {

const Vec2 kX(1, 0), kY(0, 1);

TEST(WorldRayCircle, KnownAnswers) {
  const Circle c{Vec2(5, 0), 1};
  EXPECT_DOUBLE_EQ(ray_circle(Vec2(0, 0), kX, c), 4);   // head-on
  EXPECT_EQ(ray_circle(Vec2(0, 0), -kX, c), kNoHit);    // behind
  EXPECT_EQ(ray_circle(Vec2(7, 0), kX, c), kNoHit);     // past it, moving away
  EXPECT_DOUBLE_EQ(ray_circle(Vec2(5, 0), kX, c), 1);   // from the centre: the way out
  EXPECT_DOUBLE_EQ(ray_circle(Vec2(4.5, 0), -kX, c), 0.5);  // inside, toward the near side
  // Oblique: from (5, -3) along +y, offset 0.6 from the centre: enters at y = -0.8.
  EXPECT_NEAR(ray_circle(Vec2(5.6, -3), kY, c), 3 - 0.8, 1e-12);
  const Vec2 d45 = Vec2(1, 1).normalized();
  EXPECT_NEAR(ray_circle(Vec2(0, 0), d45, Circle{Vec2(3, 3), 1}), std::sqrt(18.0) - 1, 1e-12);
}

TEST(WorldRayCircle, GrazingRays) {
  const Circle c{Vec2(5, 1), 1};
  EXPECT_DOUBLE_EQ(ray_circle(Vec2(0, 0), kX, c), 5);  // tangent: touches at (5, 0)
  EXPECT_EQ(ray_circle(Vec2(0, -1e-7), kX, c), kNoHit);  // just below: misses
  // Just above: a chord of half-length sqrt(1 - (1 - e)^2) ~ sqrt(2 e).
  const double e = 1e-6;
  EXPECT_NEAR(ray_circle(Vec2(0, e), kX, c), 5 - std::sqrt(1 - (1 - e) * (1 - e)), 1e-12);
}

TEST(WorldRaySegment, KnownAnswers) {
  const Vec2 a(2, -1), b(2, 1);
  EXPECT_DOUBLE_EQ(ray_segment(Vec2(0, 0), kX, a, b), 2);
  EXPECT_DOUBLE_EQ(ray_segment(Vec2(0, 1), kX, a, b), 2);       // through an end point
  EXPECT_EQ(ray_segment(Vec2(0, 1.0000001), kX, a, b), kNoHit);  // just past the end
  EXPECT_EQ(ray_segment(Vec2(0, 0), -kX, a, b), kNoHit);         // behind
  EXPECT_EQ(ray_segment(Vec2(0, 0), kY, a, b), kNoHit);          // parallel
  EXPECT_EQ(ray_segment(Vec2(2, -5), kY, a, b), kNoHit);         // collinear: parallel too
  const Vec2 d = Vec2(2, 0.5).normalized();
  EXPECT_NEAR(ray_segment(Vec2(0, 0), d, a, b), std::sqrt(4 + 0.25), 1e-12);
  EXPECT_DOUBLE_EQ(ray_segment(Vec2(2, 0), kX, a, b), 0);  // starting on it
}

TEST(WorldDistances, KnownAnswers) {
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(0, 1), Vec2(-1, 0), Vec2(1, 0)), 1);
  EXPECT_DOUBLE_EQ(point_segment_distance(Vec2(4, 4), Vec2(-1, 0), Vec2(1, 0)), 5);  // to the end (1, 0)
  EXPECT_DOUBLE_EQ(segment_segment_distance(Vec2(0, 0), Vec2(1, 0), Vec2(0, 2), Vec2(1, 2)), 2);
  EXPECT_DOUBLE_EQ(segment_segment_distance(Vec2(0, 0), Vec2(2, 2), Vec2(0, 2), Vec2(2, 0)), 0);  // crossing
  EXPECT_DOUBLE_EQ(segment_segment_distance(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(1, 5)), 0);  // touching
  const std::vector<Vec2> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(point_polygon_distance(Vec2(1, 1), square), 0);
  EXPECT_DOUBLE_EQ(point_polygon_distance(Vec2(5, 1), square), 3);
  EXPECT_DOUBLE_EQ(point_polygon_distance(Vec2(5, 6), square), 5);
}

TEST(WorldPolygons, ContainmentAreaSimplicity) {
  const std::vector<Vec2> l_shape{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(point_in_polygon(Vec2(0.5, 2.5), l_shape));
  EXPECT_FALSE(point_in_polygon(Vec2(2, 2), l_shape));  // in the notch
  EXPECT_DOUBLE_EQ(signed_area(l_shape), 5);
  EXPECT_TRUE(is_simple(l_shape));
  EXPECT_FALSE(is_simple({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));  // bow tie
  EXPECT_FALSE(is_simple({{0, 0}, {1, 0}, {2, 0}, {1, 0}}));  // folds back
  const auto r = wall_rectangle(Vec2(0, 0), Vec2(4, 0), 0.2);
  EXPECT_DOUBLE_EQ(signed_area(r), 0.8);
  EXPECT_TRUE(point_in_polygon(Vec2(2, 0.09), r));
  EXPECT_FALSE(point_in_polygon(Vec2(2, 0.11), r));
}

}  // namespace
}  // namespace hibre::world
