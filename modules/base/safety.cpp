#include "base/safety.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::base {

namespace {

using Vec2 = Eigen::Vector2d;

// Distance from p to segment ab.
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

double footprint_distance(const robot::Footprint& fp, const Vec2& p) {
  if (fp.is_circle()) return p.norm() - fp.radius;
  const auto& v = fp.polygon;
  bool inside = false;  // crossing number
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      inside = !inside;
    nearest = std::min(nearest, segment_distance(p, v[j], v[i]));
  }
  return inside ? -nearest : nearest;
}

namespace {

// The pose reached after the signed arc length sigma, as the rotation that
// takes B's points into its frame.
struct SweptPose {
  Vec2 pos;
  double c, s;
};
SweptPose swept_pose(double curvature, double sigma) {
  const double theta = curvature * sigma;
  const Vec2 pos = std::abs(curvature) < 1e-9
                       ? Vec2(sigma, 0)
                       : Vec2(std::sin(theta) / curvature, (1 - std::cos(theta)) / curvature);
  return {pos, std::cos(theta), std::sin(theta)};
}
Vec2 seen_from(const SweptPose& q, const Vec2& p) {
  const Vec2 d = p - q.pos;
  return Vec2(q.c * d.x() + q.s * d.y(), -q.s * d.x() + q.c * d.y());
}

}  // namespace

Vec2 in_swept_frame(const Vec2& p, double curvature, double sigma) {
  return seen_from(swept_pose(curvature, sigma), p);
}

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("base safety: ") + what);
}

// Below this speed at C a capped command is a stop: creeping the last
// millimetres only wears the margin.
constexpr double kCreep = 0.01;  // m/s

}  // namespace

void validate(const SafetyConfig& c) {
  require(std::isfinite(c.stop_margin) && c.stop_margin > 0, "stop_margin must be finite and > 0");
  require(std::isfinite(c.slowdown_distance) && c.slowdown_distance >= 0,
          "slowdown_distance must be finite and >= 0");
  require(std::isfinite(c.slowdown_speed) && c.slowdown_speed > 0, "slowdown_speed must be finite and > 0");
  require(std::isfinite(c.reaction_s) && c.reaction_s >= 0, "reaction_s must be finite and >= 0");
  require(std::isfinite(c.scan_timeout_s) && c.scan_timeout_s > 0, "scan_timeout_s must be finite and > 0");
  require(std::isfinite(c.laser.x) && std::isfinite(c.laser.y) && std::isfinite(c.laser.yaw),
          "the laser mount must be finite");
}

const char* to_string(SafetyState s) {
  switch (s) {
    case SafetyState::Clear: return "clear";
    case SafetyState::Slowdown: return "slowdown";
    case SafetyState::Stop: return "stop";
    case SafetyState::Inactive: break;
  }
  return "inactive";
}

std::vector<Vec2> scan_points(const std::vector<float>& ranges, const std::vector<bool>& valid,
                              double angle_min, double angle_increment, const LaserMount& m) {
  std::vector<Vec2> out;
  out.reserve(ranges.size());
  for (size_t i = 0; i < ranges.size() && i < valid.size(); ++i) {
    if (!valid[i] || !std::isfinite(ranges[i]) || ranges[i] <= 0) continue;
    const double a = m.yaw + angle_min + static_cast<double>(i) * angle_increment;
    out.emplace_back(m.x + ranges[i] * std::cos(a), m.y + ranges[i] * std::sin(a));
  }
  return out;
}

double free_arc_length(const robot::Footprint& fp, const std::vector<Vec2>& points, double curvature,
                       int direction, double horizon, double margin) {
  const double reach = fp.bounding_radius();
  // A step short enough that no point crosses the margin between two steps,
  // the footprint's far corners sweeping faster on a tight arc.
  const double ds = std::min(0.02, margin / (2 * (1 + std::abs(curvature) * reach)));
  std::vector<Vec2> near;
  for (const Vec2& p : points)
    if (p.norm() <= horizon + reach + margin) near.push_back(p);
  if (near.empty()) return std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(std::ceil(horizon / ds));
  // A point blocks where the footprint comes within the margin of it while
  // getting closer: one the motion leaves behind (backing away from the wall
  // that stopped the robot) never does, however near it is.
  //
  // The footprint lies within `reach` of C, so a point farther than reach +
  // margin from C (in the pose's frame) is at least margin from the
  // footprint and cannot block there: its distance to the polygon (most of
  // the base's CPU when it was computed for every point at every step) is
  // computed only when a point is that near, and the previous step's
  // distance, which the test needs, is recomputed then if it was skipped.
  // The verdict is the one of computing every distance, bit for bit (the
  // slack covers rounding; safety_test checks it against that).
  const double far = (reach + margin) * (1 + 1e-9) + 1e-9;
  const auto distance_at = [&](const Vec2& p, int i) {
    return footprint_distance(fp, i == 0 ? p : in_swept_frame(p, curvature, direction * i * ds));
  };
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> last(near.size(), unknown);  // the previous step's distance, if computed
  for (int i = 1; i <= steps; ++i) {
    const SweptPose pose = swept_pose(curvature, direction * i * ds);  // at this signed arc length
    for (size_t k = 0; k < near.size(); ++k) {
      const Vec2 q = seen_from(pose, near[k]);
      if (q.squaredNorm() > far * far) {
        last[k] = unknown;
        continue;
      }
      const double dist = footprint_distance(fp, q);
      if (dist < margin) {
        const double before = std::isnan(last[k]) ? distance_at(near[k], i - 1) : last[k];
        if (dist < before) return (i - 1) * ds;  // the last pose that was free
      }
      last[k] = dist;
    }
  }
  return std::numeric_limits<double>::infinity();
}

SafetyVerdict check(const robot::Geometry& g, const SafetyConfig& c, const std::vector<Vec2>& points,
                    const robot::WheelCommand& wanted, double speed_now, double wheel_accel_max) {
  SafetyVerdict out;
  if (!c.enabled) return out;
  out.state = SafetyState::Clear;
  const robot::BaseTwist t = robot::to_twist(g, wanted);
  const double v = std::abs(t.v);
  if (v < 1e-9) return out;  // a rotation in place (or a stop) passes
  // The limiter ramps the faster wheel at wheel_accel_max and the other in
  // proportion, so C decelerates at this.
  const double peak = std::max(std::abs(wanted.q_ri), std::abs(wanted.q_le));
  const double decel = wheel_accel_max * v / peak;
  // Travelled at the current speed (not the wanted one, which may be full
  // speed at a wall) before the cap takes effect.
  const double reaction = std::abs(speed_now) * c.reaction_s;
  const double horizon = std::max(v * v / (2 * decel) + reaction, c.slowdown_distance) + 0.05;
  out.free_distance = free_arc_length(g.footprint, points, t.omega / t.v, t.v > 0 ? 1 : -1, horizon,
                                      c.stop_margin);
  if (std::isinf(out.free_distance)) return out;
  double cap = std::sqrt(2 * decel * std::max(0.0, out.free_distance - reaction));
  if (out.free_distance < c.slowdown_distance) cap = std::min(cap, c.slowdown_speed);
  if (cap >= v) return out;
  if (cap < kCreep) cap = 0;
  out.scale = cap / v;
  out.state = cap > 0 ? SafetyState::Slowdown : SafetyState::Stop;
  return out;
}

}  // namespace hibre::base
