#include "avoid/points.hpp"

#include "avoid/coarse_angle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::avoid {

namespace {
double point_segment(const Vec2& p, const Vec2& a, const Vec2& b, Vec2* foot) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  *foot = a + t * ab;
  return (p - *foot).norm();
}

// c, s: cos and sin of odom.theta.
// The distance from p to a polygon's boundary, and its nearest point there.
double boundary_distance(const std::vector<Vec2>& polygon, const Vec2& p, Vec2* foot) {
  double best = 1e18;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    Vec2 f;
    const double d = point_segment(p, polygon[j], polygon[i], &f);
    if (d < best) best = d, *foot = f;
  }
  return best;
}

Vec2 to_base(const robot::BasePose& odom, double c, double s, const Vec2& w) {
  const Vec2 d = w - Vec2(odom.x, odom.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Vec2 to_odom(const robot::BasePose& odom, double c, double s, const Vec2& b) {
  return {odom.x + c * b.x() - s * b.y(), odom.y + s * b.x() + c * b.y()};
}

// Whether l (laser frame, before the yaw) lies in [fov_min, fov_max]: the
// bearing remainder(atan2(l) - yaw, 2 pi) compared with the bounds. Most
// points are far from the bounds (and from the bearing's wrap at +-pi), and
// there the coarse bearing gives the same answer without an atan2 and a
// remainder (a twentieth of the avoid step); near them the exact one decides.
bool in_view(const Vec2& l, double yaw, double fov_min, double fov_max) {
  constexpr double kNear = 1e-3;  // rad, well above the coarse bearing's error and rounding
  static_assert(kNear > 10 * kCoarseAtan2Error, "the margin covers the coarse bearing");
  double a = coarse_atan2(l.y(), l.x()) - yaw;
  if (std::abs(a) > 3 * M_PI) {
    a = std::remainder(a, 2 * M_PI);
  } else if (a > M_PI) {
    a -= 2 * M_PI;
  } else if (a < -M_PI) {
    a += 2 * M_PI;
  }
  if (std::abs(a) < M_PI - kNear) {
    if (a > fov_min + kNear && a < fov_max - kNear) return true;
    if (a < fov_min - kNear || a > fov_max + kNear) return false;
  }
  const double bearing = std::remainder(std::atan2(l.y(), l.x()) - yaw, 2 * M_PI);
  return bearing >= fov_min && bearing <= fov_max;
}
}  // namespace

Outline::Outline(const robot::Footprint& f) {
  if (f.is_circle()) {
    radius_ = f.radius;
    bounding_radius_ = half_width_ = front_ = f.radius;
    back_ = -f.radius;
    return;
  }
  polygon_ = f.polygon;
  front_ = -1e9, back_ = 1e9;
  for (const auto& v : polygon_) {
    bounding_radius_ = std::max(bounding_radius_, v.norm());
    half_width_ = std::max(half_width_, std::abs(v.y()));
    front_ = std::max(front_, v.x());
    back_ = std::min(back_, v.x());
  }
}

bool Outline::contains(const Vec2& p) const {
  if (radius_ > 0) return p.norm() <= radius_;
  bool in = false;  // even-odd rule
  for (size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
    const Vec2 &a = polygon_[i], &b = polygon_[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double Outline::distance(const Vec2& p, Vec2* away) const {
  if (radius_ > 0) {
    const double n = p.norm();
    if (away) *away = n > 1e-12 ? Vec2(p / n) : Vec2(1, 0);
    return std::max(0.0, n - radius_);
  }
  Vec2 best_foot(0, 0);
  const double best = boundary_distance(polygon_, p, &best_foot);
  const bool inside = contains(p);
  if (away) {
    // Inside, the way out is toward the nearest edge, away from the point.
    const Vec2 d = inside ? Vec2(best_foot - p) : Vec2(p - best_foot);
    *away = d.norm() > 1e-12 ? Vec2(d / d.norm()) : Vec2(p.norm() > 1e-12 ? Vec2(p / p.norm()) : Vec2(1, 0));
  }
  return inside ? 0.0 : best;
}

double Outline::signed_distance(const Vec2& p) const {
  if (radius_ > 0) return p.norm() - radius_;
  Vec2 foot;
  const double best = boundary_distance(polygon_, p, &foot);
  return contains(p) ? -best : best;
}

void scan_points(const ScanView& scan, const LaserMount& mount, std::vector<Vec2>& out) {
  BeamTable table;
  scan_points(scan, mount, table, out);
}

void scan_points(const ScanView& scan, const LaserMount& mount, BeamTable& table, std::vector<Vec2>& out) {
  if (scan.n < 0 || (scan.n > 0 && scan.ranges == nullptr))
    throw std::invalid_argument("avoid: a scan with n = " + std::to_string(scan.n) + " and no ranges");
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) ||
      !std::isfinite(scan.range_max) || scan.range_max <= 0)
    throw std::invalid_argument("avoid: a scan's angle_min, angle_increment and range_max must be finite "
                                "(range_max > 0)");
  if (table.n != scan.n || table.angle_min != scan.angle_min || table.angle_increment != scan.angle_increment ||
      table.yaw != mount.yaw) {
    table = {scan.n, scan.angle_min, scan.angle_increment, mount.yaw, {}, {}};
    for (int i = 0; i < scan.n; ++i) {
      const double a = mount.yaw + scan.angle_min + i * scan.angle_increment;
      table.cos.push_back(std::cos(a));
      table.sin.push_back(std::sin(a));
    }
  }
  // A hit at range_max is the laser saying "nothing"; keep a hair of slack for float ranges.
  const double no_hit = scan.range_max - 1e-3;
  for (int i = 0; i < scan.n; ++i) {
    if (scan.valid && !scan.valid[i]) continue;
    const double r = scan.ranges[i];
    if (!(r > 0) || !std::isfinite(r) || r >= no_hit) continue;
    out.emplace_back(mount.x + r * table.cos[static_cast<size_t>(i)], mount.y + r * table.sin[static_cast<size_t>(i)]);
  }
}

bool PointMemory::first_in_cell(const Vec2& w) {
  const int64_t ix = static_cast<int64_t>(std::floor(w.x() / 0.04)), iy = static_cast<int64_t>(std::floor(w.y() / 0.04));
  const int64_t key = (ix << 32) ^ (iy & 0xffffffff);
  static_assert((kTable & (kTable - 1)) == 0, "a power of two");
  size_t i = static_cast<size_t>((static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ull) >> 40) & (kTable - 1);
  for (int probe = 0; probe < kTable; ++probe, i = (i + 1) & (kTable - 1)) {
    int64_t& slot = cells_[i];
    if (slot == std::numeric_limits<int64_t>::min()) {
      slot = key;
      return true;
    }
    if (slot == key) return false;
  }
  return false;  // full: drop
}

void PointMemory::update(const robot::BasePose& odom, const std::vector<Vec2>& scan_base,
                         const LaserMount& mount, double fov_min, double fov_max, double radius,
                         int max_points) {
  kept_.clear();
  kept_recent_.clear();
  std::vector<Vec2>& kept = kept_;
  std::vector<uint8_t>& recent = kept_recent_;
  const double r2 = radius * radius;
  const double c = std::cos(odom.theta), s = std::sin(odom.theta);
  std::fill(cells_.begin(), cells_.end(), std::numeric_limits<int64_t>::min());
  for (const auto& w : points_) {
    const Vec2 b = to_base(odom, c, s, w);
    if (b.squaredNorm() > r2) continue;
    // Bearing in the laser frame: inside the field of view, the new scan decides.
    if (in_view(b - Vec2(mount.x, mount.y), mount.yaw, fov_min, fov_max)) continue;
    if (!first_in_cell(w)) continue;
    kept.push_back(w);
    recent.push_back(0);
  }
  for (const auto& b : scan_base) {
    if (b.squaredNorm() > r2) continue;
    const Vec2 w = to_odom(odom, c, s, b);
    if (!first_in_cell(w)) continue;
    kept.push_back(w);
    recent.push_back(1);
  }
  // Too many: drop the oldest (they come first).
  if (static_cast<int>(kept.size()) > max_points) {
    const size_t drop = kept.size() - static_cast<size_t>(max_points);
    kept.erase(kept.begin(), kept.begin() + static_cast<long>(drop));
    recent.erase(recent.begin(), recent.begin() + static_cast<long>(drop));
  }
  points_.swap(kept);
  recent_.swap(recent);
}

void PointMemory::recalled(const robot::BasePose& odom, std::vector<Vec2>& out) const {
  const double c = std::cos(odom.theta), s = std::sin(odom.theta);
  for (size_t i = 0; i < points_.size(); ++i) {
    if (!recent_[i]) out.push_back(to_base(odom, c, s, points_[i]));
  }
}

}  // namespace hibre::avoid
