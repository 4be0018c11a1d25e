#pragma once
// 2D geometry of the obstacles, in the floor plane (metres): rays, distances,
// containment. The simulator's laser, collision test and clearance are built
// on these few functions, and the brute-force raycast (the tests' oracle) calls
// exactly the same ones as the grid-accelerated one.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace hibre::world {

using Vec2 = Eigen::Vector2d;

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct Circle {
  Vec2 centre{0, 0};
  double radius = 0;
};

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Rays: origin o, unit direction d. Each returns the smallest t >= 0 at which
// o + t d lies on the shape's boundary, or kNoHit. A ray starting inside a
// circle therefore meets its boundary on the way out: a laser inside an
// obstacle sees the obstacle's inner surface, as it would through a solid
// polygon's edges. Shapes entirely behind the origin are never hit.
// (Inline: the laser calls them millions of times per second.)
inline double ray_circle(const Vec2& o, const Vec2& d, const Circle& c);
// A ray parallel to the segment misses it (a collinear ray meets a solid
// obstacle's adjacent edges instead).
inline double ray_segment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b);

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);
// 0 when the segments touch or cross.
double segment_segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Polygons are closed vertex loops (last vertex joins the first).
// Even-odd rule; points on the boundary may go either way (callers that care
// also test the distance to the edges).
bool point_in_polygon(const Vec2& p, const std::vector<Vec2>& polygon);
double signed_area(const std::vector<Vec2>& polygon);  // > 0 for counter-clockwise
// True if no two non-adjacent edges touch and no two adjacent edges fold back.
bool is_simple(const std::vector<Vec2>& polygon);

// Distance from a point to a polygon's area (0 inside).
double point_polygon_distance(const Vec2& p, const std::vector<Vec2>& polygon);

// The rectangle of a wall: the segment from-to thickened by thickness/2 on
// each side, counter-clockwise.
std::vector<Vec2> wall_rectangle(const Vec2& from, const Vec2& to, double thickness);

inline double ray_circle(const Vec2& o, const Vec2& d, const Circle& c) {
  const double ox = c.centre.x() - o.x(), oy = c.centre.y() - o.y();
  const double b = ox * d.x() + oy * d.y();                  // along the ray to the centre's foot
  const double q = ox * ox + oy * oy - c.radius * c.radius;  // > 0: origin outside
  if (q > 0 && b <= 0) return kNoHit;                        // outside and moving away
  const double disc = b * b - q;
  if (disc < 0) return kNoHit;
  const double s = std::sqrt(disc);
  const double t_in = b - s;
  if (t_in >= 0) return t_in;
  const double t_out = b + s;
  return t_out >= 0 ? t_out : kNoHit;
}

inline double ray_segment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double denom = d.x() * ey - d.y() * ex;
  if (denom == 0) return kNoHit;
  const double ax = a.x() - o.x(), ay = a.y() - o.y();
  const double t = (ax * ey - ay * ex) / denom;
  if (t < 0) return kNoHit;
  const double s = (ax * d.y() - ay * d.x()) / denom;
  return (s >= 0 && s <= 1) ? t : kNoHit;
}

}  // namespace hibre::world
