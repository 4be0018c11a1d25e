#include "robot/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hibre::robot {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Proper intersection or touching of segments [p, q] and [r, s].
bool segments_touch(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                    const Eigen::Vector2d& s) {
  const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p);
  const double d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double d) {
    return d == 0 && std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
  };
  return on(p, q, r, d1) || on(p, q, s, d2) || on(r, s, p, d3) || on(r, s, q, d4);
}

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw GeometryError(field, what);
}

void require_positive(double v, const std::string& field) {
  require(std::isfinite(v) && v > 0, field, "must be finite and > 0, got " + std::to_string(v));
}

void require_finite(double v, const std::string& field) {
  require(std::isfinite(v), field, "must be finite, got " + std::to_string(v));
}

}  // namespace

double Footprint::bounding_radius() const {
  if (is_circle()) return radius;
  double r = 0;
  for (const auto& v : polygon) r = std::max(r, v.norm());
  return r;
}

// The polygon must be simple (no two non-adjacent edges touch) so that the
// collision test's "inside or crossing" logic holds.
static void validate_footprint(const Footprint& f) {
  if (f.is_circle()) {
    require(std::isfinite(f.radius), "footprint.radius", "must be finite");
    require(f.polygon.empty(), "footprint", "must be a circle or a polygon, not both");
    return;
  }
  require(f.radius == 0, "footprint.radius", "must be > 0");
  const auto& p = f.polygon;
  const std::size_t n = p.size();
  require(n >= 3, "footprint.polygon", "needs at least 3 vertices, got " + std::to_string(n));
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    require(p[i].allFinite(), "footprint.polygon", "vertex " + std::to_string(i) + " is not finite");
    area2 += cross(p[i], p[(i + 1) % n]);
  }
  require(area2 > 0, "footprint.polygon",
          "must list its vertices counter-clockwise (seen from above) with a non-zero area");
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent && segments_touch(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
        throw GeometryError("footprint.polygon", "edges " + std::to_string(i) + " and " +
                                                     std::to_string(j) + " cross: not a simple polygon");
      }
    }
  }
}

void validate(const Geometry& g) {
  require_positive(g.wheel_radius, "wheel_radius");
  require_positive(g.half_axle, "half_axle");
  require_finite(g.pan_axis_forward, "pan_axis_forward");
  require_finite(g.camera_forward, "camera_forward");
  require_finite(g.camera_left, "camera_left");
  require_positive(g.camera_height, "camera_height");
  require_positive(g.wheel_speed_max, "wheel_speed_max");
  require_positive(g.wheel_accel_max, "wheel_accel_max");
  require_finite(g.pan_min, "pan_min");
  require_finite(g.pan_max, "pan_max");
  require(g.pan_min < g.pan_max, "pan_min", "must be < pan_max");
  require_positive(g.pan_rate_max, "pan_rate_max");
  validate_footprint(g.footprint);
}

}  // namespace hibre::robot
