// Avoid's ways out where no forward motion is safe: creeping straight
// ahead along a post, and backing up (on the trail it came by, when asked).
// Kept apart from the field and the modes (avoid.cpp) that call them.
#include "avoid/avoid.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::avoid {

bool Avoid::creep(const std::vector<Vec2>& pts, double margin, Output& out) {
  // Straight ahead, slowly, where no turn and no back-up is safe: beside a
  // post that every turn would sweep into (a rectangle's corners reach
  // farther than its flank), moving along it is what frees the turn; without
  // it the robot stands there for good (nav-field, fig13).
  const Config& c = config_;
  const double ahead = open_[static_cast<size_t>(direction_index(0, c.directions))];
  const double v = std::min(0.25 * c.v_max, std::sqrt(2 * c.accel * std::max(0.0, ahead - margin)));
  if (v < 0.01 || time_to_contact(pts, outline_, v, 0, margin, c.horizon) <= c.horizon) return false;
  out.v = v;
  out.omega = 0;
  state_.spin_sign = 0;
  return true;
}

bool Avoid::on_trail(const robot::BasePose& odom, double v, double omega, double t) const {
  const auto& trail = state_.trail;
  if (trail.size() < 2) return false;
  // The pose after t on the arc, then the rear corners in the odometry frame:
  // each must lie within the body's half width of the trail's polyline.
  const double th = omega * t;
  const double x = std::abs(omega) < 1e-9 ? v * t : v / omega * std::sin(th);
  const double y = std::abs(omega) < 1e-9 ? 0 : v / omega * (1 - std::cos(th));
  const double c0 = std::cos(odom.theta), s0 = std::sin(odom.theta);
  const Vec2 at(odom.x + c0 * x - s0 * y, odom.y + s0 * x + c0 * y);
  const double h = odom.theta + th, ch = std::cos(h), sh = std::sin(h);
  const double w = outline_.half_width();
  for (double side : {-1.0, 1.0}) {
    const Vec2 corner = at + Vec2(ch * outline_.back() - sh * side * w, sh * outline_.back() + ch * side * w);
    double best = 1e18;
    for (size_t i = 1; i < trail.size(); ++i) {
      const Vec2 a = trail[i - 1], ab = trail[i] - a;
      const double u = std::clamp((corner - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
      best = std::min(best, (a + u * ab - corner).norm());
    }
    if (best <= w + config_.margin) continue;
    // Or inside the footprint at a pose it has been at (where it turned on
    // the spot, the corridor along C's path is narrower than what it swept).
    bool covered = false;
    for (size_t i = 0; i < trail.size() && !covered; ++i) {
      const Vec2 d = corner - trail[i];
      const double c = std::cos(state_.trail_theta[i]), s = std::sin(state_.trail_theta[i]);
      covered = outline_.contains(Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y()));
    }
    if (!covered) return false;
  }
  return true;
}

bool Avoid::back_up(const std::vector<Vec2>& pts, const Repulsion& rep, double margin, const robot::BasePose& odom,
                    Output& out) {
  const Config& c = config_;
  // Reversing while turning the nose away from the nearest point opens the way ahead.
  const double turn = rep.seen ? -(rep.nearest_bearing < 0 ? -1.0 : 1.0) * 0.5 * c.omega_max : 0.0;
  for (double w : {turn, 0.0}) {
    if (c.back_up_on_trail && !on_trail(odom, -c.v_back, w, 0.5 * c.horizon)) continue;
    if (time_to_contact(pts, outline_, -c.v_back, w, margin, 0.5 * c.horizon) > 0.5 * c.horizon) {
      out.v = -c.v_back;
      out.omega = w;
      out.mode = Mode::back_up;
      state_.spin_sign = 0;
      return true;
    }
  }
  return false;
}

}  // namespace hibre::avoid
