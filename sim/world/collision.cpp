#include "world/collision.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::world {

PlacedFootprint place(const robot::Footprint& footprint, const robot::BasePose& pose) {
  PlacedFootprint f;
  f.centre = Vec2(pose.x, pose.y);
  if (footprint.is_circle()) {
    f.is_circle = true;
    f.radius = footprint.radius;
    f.lo = f.centre - Vec2::Constant(f.radius);
    f.hi = f.centre + Vec2::Constant(f.radius);
    return f;
  }
  f.is_circle = false;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  f.lo = Vec2::Constant(kNoHit);
  f.hi = Vec2::Constant(-kNoHit);
  for (const auto& v : footprint.polygon) {
    const Vec2 w = f.centre + Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
    f.polygon.push_back(w);
    f.lo = f.lo.cwiseMin(w);
    f.hi = f.hi.cwiseMax(w);
  }
  return f;
}

double distance_to_circle(const PlacedFootprint& f, const Circle& c) {
  const double d = f.is_circle ? (c.centre - f.centre).norm() - f.radius
                               : point_polygon_distance(c.centre, f.polygon);
  return std::max(0.0, d - c.radius);
}

double distance_to_polygon(const PlacedFootprint& f, const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (f.is_circle) return std::max(0.0, point_polygon_distance(f.centre, polygon) - f.radius);
  // Two simple polygons overlap iff an edge of one meets an edge of the other
  // or one holds a vertex of the other; else their distance is an edge-edge one.
  if (point_in_polygon(f.polygon[0], polygon) || point_in_polygon(polygon[0], f.polygon)) return 0;
  double best = kNoHit;
  const std::size_t m = f.polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      best = std::min(best, segment_segment_distance(polygon[i], polygon[(i + 1) % n], f.polygon[j],
                                                     f.polygon[(j + 1) % m]));
      if (best == 0) return 0;
    }
  }
  return best;
}

std::optional<ObstacleRef> first_collision(const ObstacleMap& map, const robot::Footprint& footprint,
                                           const robot::BasePose& pose) {
  const PlacedFootprint f = place(footprint, pose);
  std::optional<ObstacleRef> hit;
  // Obstacles crossing the footprint's box are listed in the cells under it.
  map.for_each_near(
      f.lo, f.hi,
      [&](uint32_t i) {
        if (!hit && distance_to_circle(f, map.circles()[i]) <= 0) {
          hit = ObstacleRef{ObstacleRef::Kind::circle, static_cast<int>(i)};
        }
      },
      [&](uint32_t p) {
        if (!hit && distance_to_polygon(f, map.polygons()[p]) <= 0) {
          hit = ObstacleRef{ObstacleRef::Kind::polygon, static_cast<int>(p)};
        }
      });
  if (hit) return hit;
  // A footprint wholly inside a large polygon touches none of its edges' cells.
  for (std::size_t p = 0; p < map.polygons().size(); ++p) {
    if (point_in_polygon(f.is_circle ? f.centre : f.polygon[0], map.polygons()[p])) {
      return ObstacleRef{ObstacleRef::Kind::polygon, static_cast<int>(p)};
    }
  }
  return std::nullopt;
}

Clearance clearance(const ObstacleMap& map, const robot::Footprint& footprint,
                    const robot::BasePose& pose) {
  const PlacedFootprint f = place(footprint, pose);
  Clearance out;
  for (std::size_t i = 0; i < map.circles().size(); ++i) {
    const double d = distance_to_circle(f, map.circles()[i]);
    if (d < out.distance) out = {d, ObstacleRef{ObstacleRef::Kind::circle, static_cast<int>(i)}};
  }
  for (std::size_t p = 0; p < map.polygons().size(); ++p) {
    const double d = distance_to_polygon(f, map.polygons()[p]);
    if (d < out.distance) out = {d, ObstacleRef{ObstacleRef::Kind::polygon, static_cast<int>(p)}};
  }
  return out;
}

}  // namespace hibre::world
