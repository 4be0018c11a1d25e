#include "servo/qrep_blend.hpp"

#include <algorithm>
#include <stdexcept>

namespace hibre::servo {

Blended blend_with_avoidance(const QrepSample* r, int64_t now_utime, const Eigen::Vector3d& q_task,
                             const std::function<double()>& task_mu, const BlendSettings& s) {
  Blended b;
  b.q = q_task;
  if (r == nullptr || !r->active || static_cast<double>(now_utime - r->utime) * 1e-6 > s.max_age_s) return b;
  if (!r->q_rep.allFinite()) return b;
  try {
    double mu = task_mu();
    // The task's weight grows as its features drift, which they do most
    // while the avoidance works hardest: near an obstacle mu is also bounded
    // by the clearance.
    const double d0 = s.proximity_stop, d1 = s.proximity_free;
    if (r->nearest_range > 0 && d1 > d0) {
      const double k = std::clamp((r->nearest_range - d0) / (d1 - d0), 0.0, 1.0);
      mu = std::min(mu, s.mu.mu_min + k * (s.mu.mu_max - s.mu.mu_min));
    }
    b.q = pancomp::blend(mu, q_task, r->q_rep, s.pan);
    b.mu = mu;
    b.blending = true;
    b.q_rep = r->q_rep;
  } catch (const std::invalid_argument&) {
    b = Blended{};
    b.q = q_task;
  }
  return b;
}

}  // namespace hibre::servo
