#include "avoid/field.hpp"

#include "avoid/coarse_angle.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::avoid {

namespace {
// Distances below this are taken as this: a point on the outline must push
// hard, not infinitely.
constexpr double kMinDistance = 0.02;
}  // namespace

Repulsion repulsion(const std::vector<Vec2>& points, const Outline& outline, const Config& c, double motion,
                    const std::vector<double>* bearings) {
  Repulsion r;
  const int s = c.sectors;
  // Fixed-size scratch for the common sector counts: no allocation per scan.
  constexpr int kMaxSectors = 720;
  double best[kMaxSectors];
  Vec2 away[kMaxSectors];
  double bearing[kMaxSectors];
  std::fill(best, best + s, 1e18);
  const auto bearing_of = [&](size_t i) {
    return bearings ? (*bearings)[i] : std::atan2(points[i].y(), points[i].x());
  };
  double nearest = 1e18;
  size_t nearest_i = points.size();
  // The outline lies within its bounding radius of C, so a point farther
  // from C than that plus both the influence distance and the nearest
  // distance so far is neither nearer nor within the influence: it changes
  // nothing, and its distance to the outline is spared. The slack is far
  // above rounding and far below any distance that matters.
  const double bound = outline.bounding_radius() + 1e-6;
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec2& p = points[i];
    const double skip = std::max(nearest, c.influence_distance) + bound;
    if (p.squaredNorm() > skip * skip) continue;
    Vec2 a;
    const double d = outline.distance(p, &a);
    if (d < nearest) nearest = d, nearest_i = i;
    if (d >= c.influence_distance) continue;
    const double b = bearing_of(i);
    // Sectors centred on the heading, and rounding half away from zero, so
    // that a scene symmetric about the heading gives a symmetric force.
    const int id = static_cast<int>(std::lround(b / (2 * M_PI) * s));
    const int k = ((id % s) + s) % s;
    if (d < best[k]) best[k] = d, away[k] = a, bearing[k] = b;
  }
  r.seen = nearest < 1e18;
  r.nearest = r.seen ? nearest : 0;
  if (nearest_i < points.size()) {
    r.nearest_bearing = bearing_of(nearest_i);
    r.nearest_point = points[nearest_i];
  }
  const double inv0 = 1 / c.influence_distance;
  for (int k = 0; k < s; ++k) {
    if (best[k] >= c.influence_distance) continue;
    r.any = true;
    const double d = std::max(best[k], kMinDistance);
    const double w = 0.5 * (1 + std::cos(bearing[k] - motion));
    r.force -= w * c.gain * (1 / d - inv0) / (d * d) * away[k];
  }
  const double n = r.force.norm();
  if (n > c.force_max) r.force *= c.force_max / n;
  return r;
}

int direction_index(double angle, int directions) {
  const double a = std::remainder(angle, 2 * M_PI);  // [-pi, pi]
  int k = static_cast<int>(std::lround((a + M_PI) / (2 * M_PI) * directions));
  return ((k % directions) + directions) % directions;
}

void open_distances(const std::vector<Vec2>& points, double radius, int directions, double max_distance,
                    std::vector<double>& out, const std::vector<double>* bearings) {
  out.assign(static_cast<size_t>(directions), max_distance);
  const double step = 2 * M_PI / directions;
  // Unit vectors of the headings: along and across are then dot and cross
  // products, no trigonometry per point and heading.
  thread_local std::vector<Vec2> unit;
  if (static_cast<int>(unit.size()) != directions) {
    unit.resize(static_cast<size_t>(directions));
    for (int k = 0; k < directions; ++k)
      unit[static_cast<size_t>(k)] = {std::cos(direction_angle(k, directions)), std::sin(direction_angle(k, directions))};
  }
  const double reach = max_distance + radius;
  // The headings tried per point are a candidate range only: the test below
  // decides for each. Headings whose swept disc can meet p lie within
  // asin(R/d) of its bearing (all of the half-plane toward it once p is
  // inside the disc); half a step more so that no bin centre in between is
  // skipped. Any wider range gives the same distances, since a heading
  // beyond that fails the test by a margin far above rounding (|across|
  // exceeds R by R (1 - cos(step / 2)) or more, or along < 0 by as much). So
  // the range comes from bounds that cost no asin and no atan2 (a tenth of
  // the avoid step): asin(x) <= x + (pi/2 - 1) x^3 on [0, 1], and a bearing
  // within kCoarseAtan2Error.
  constexpr double kWiden = 1e-3;  // rad, well above the coarse bearing's error and rounding
  static_assert(kWiden > 10 * kCoarseAtan2Error, "the widening covers the coarse bearing");
  const double r2 = radius * radius;
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec2& p = points[i];
    const double d = p.norm();
    if (d > reach) continue;
    const double b = bearings ? (*bearings)[i] : coarse_atan2(p.y(), p.x());
    const double x = radius / d;
    const double half = (d > radius ? std::min(M_PI / 2, x + (M_PI / 2 - 1) * x * x * x) : M_PI / 2) + step / 2 + kWiden;
    const int k0 = static_cast<int>(std::floor((b - half + M_PI) / step));
    const int k1 = static_cast<int>(std::ceil((b + half + M_PI) / step));
    // k0 .. k1 modulo the headings, without a division per heading.
    const int count = std::min(k1 - k0 + 1, directions);
    int k = ((k0 % directions) + directions) % directions;
    // The disc's centre is within R of p when it touches it, so t >= d - R
    // (less a slack far above rounding): a heading already that short is
    // left as it is, before its products.
    const double at_least = d - radius - 1e-9;
    for (int j = 0; j < count; ++j, k = k + 1 == directions ? 0 : k + 1) {
      double& o = out[static_cast<size_t>(k)];
      if (at_least >= o) continue;
      const Vec2& u = unit[static_cast<size_t>(k)];
      const double along = u.dot(p), across = u.x() * p.y() - u.y() * p.x();
      if (along <= 0 || std::abs(across) >= radius) continue;
      // t >= along - R (the root is at most R, rounding included): a point
      // that far cannot shorten this heading; spare the root.
      if (along - radius >= o) continue;
      const double t = std::max(0.0, along - std::sqrt(r2 - across * across));
      if (t < o) o = t;
    }
  }
}

double time_to_contact(const std::vector<Vec2>& points, const Outline& outline, double v, double omega,
                       double margin, double horizon, double step) {
  // Only points the grown footprint can reach within the horizon matter.
  const double reach = std::abs(v) * horizon + outline.bounding_radius() + margin;
  const double reach2 = reach * reach;
  thread_local std::vector<Vec2> near;
  near.clear();
  for (const auto& p : points) {
    if (p.squaredNorm() <= reach2) near.push_back(p);
  }
  if (near.empty()) return horizon + 1;
  // Steps short enough that the footprint moves at most 3 cm or 0.08 rad in
  // one (no post slips between two checks), and no shorter than needed.
  step = std::min(step, std::min(0.03 / std::max(std::abs(v), 1e-9), 0.08 / std::max(std::abs(omega), 1e-9)));
  step = std::max(step, horizon / 64);
  const double reject = outline.bounding_radius() + margin;
  const double reject2 = reject * reject;
  // Each point's signed distance at the previous step (far: beyond the
  // grown footprint's circle, so one that comes within margin was closing in).
  thread_local std::vector<double> last;
  last.assign(near.size(), 1e18);
  for (size_t k = 0; k < near.size(); ++k)
    if (near[k].squaredNorm() <= reject2) last[k] = outline.signed_distance(near[k]);
  // Tolerance on "closer": a flank sliding along a wall keeps its distance
  // up to rounding.
  constexpr double kCloser = 1e-9;
  bool first = true;
  for (double t = step; t <= horizon + 1e-9; t += step, first = false) {
    // The pose after t on the arc (exact for constant v, omega).
    const double th = omega * t;
    double x, y;
    if (std::abs(omega) < 1e-9) {
      x = v * t, y = 0;
    } else {
      x = v / omega * std::sin(th), y = v / omega * (1 - std::cos(th));
    }
    const double c = std::cos(th), s = std::sin(th);
    for (size_t k = 0; k < near.size(); ++k) {
      const Vec2& p = near[k];
      const double dx = p.x() - x, dy = p.y() - y;
      if (dx * dx + dy * dy > reject2) {  // beyond the grown footprint's circle
        last[k] = 1e18;
        continue;
      }
      const double d = outline.signed_distance(Vec2(c * dx + s * dy, -s * dx + c * dy));
      if (first && last[k] < margin && d <= last[k]) return 0;  // within margin, not moving away
      if (d < margin && d < last[k] - kCloser) return t;
      last[k] = d;
    }
  }
  return horizon + 1;
}

}  // namespace hibre::avoid
