#include "world/integrate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::world {

SlipModel::SlipModel(double mean, double std, uint32_t seed) : mean_(mean), std_(std), rng_(seed) {
  if (!std::isfinite(mean) || !std::isfinite(std) || std < 0) {
    throw std::invalid_argument("SlipModel: mean must be finite and std finite and >= 0");
  }
}

Slip SlipModel::draw() {
  const double right = mean_ + std_ * normal_(rng_);
  const double left = mean_ + std_ * normal_(rng_);
  return {std::clamp(right, 0.0, 2.0), std::clamp(left, 0.0, 2.0)};
}

State integrate(const robot::Geometry& g, const State& s, const robot::WheelCommand& q, double dt,
                const Slip& slip) {
  if (!(dt >= 0) || !std::isfinite(dt)) throw std::invalid_argument("integrate: dt must be finite and >= 0");
  if (!std::isfinite(q.q_ri) || !std::isfinite(q.q_le) || !std::isfinite(q.q_pl)) {
    throw std::invalid_argument("integrate: the wheel command must be finite");
  }
  if (!std::isfinite(slip.right) || !std::isfinite(slip.left)) {
    throw std::invalid_argument("integrate: slip factors must be finite");
  }
  // Ground speeds of the wheels, then eq. 13's v and omega.
  const robot::BaseTwist t = robot::to_twist(g, {slip.right * q.q_ri, slip.left * q.q_le, q.q_pl});
  State n = s;
  const double dtheta = t.omega * dt;
  if (std::abs(dtheta) < 1e-9) {
    // Straight line; the midpoint heading keeps the error O(dtheta^2) negligible.
    const double mid = s.theta + dtheta / 2;
    n.x += t.v * dt * std::cos(mid);
    n.y += t.v * dt * std::sin(mid);
  } else {
    const double radius = t.v / t.omega;
    n.x += radius * (std::sin(s.theta + dtheta) - std::sin(s.theta));
    n.y -= radius * (std::cos(s.theta + dtheta) - std::cos(s.theta));
  }
  n.theta = wrap_angle(s.theta + dtheta);
  n.pan = std::clamp(s.pan + q.q_pl * dt, g.pan_min, g.pan_max);
  n.wheel_ri += q.q_ri * dt;
  n.wheel_le += q.q_le * dt;
  return n;
}

}  // namespace hibre::world
