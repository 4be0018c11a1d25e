#pragma once
// The blend with the obstacle avoidance (eq. 11) as every task of the servo
// applies it (GotoObject, FollowWall, TurnCorner), pure: q = mu q_task +
// (1 - mu) q^rep while pancomp's latest q^rep is recent and AVOID active,
// else q_task unchanged. mu is the task's own weight (GotoObject: eq. 12 on
// the target's centroid), bounded near an obstacle by the clearance: mu_min
// at proximity_stop, no bound from proximity_free on, so that a task cannot
// drive into what AVOID pushes away from (modules/servo/README.md).
#include <cstdint>
#include <functional>

#include <Eigen/Core>

#include "pancomp/mu_blend.hpp"

namespace hibre::servo {

// What the blend needs of pancomp's qrep_t.
struct QrepSample {
  int64_t utime = 0;
  bool active = false;
  Eigen::Vector3d q_rep{0, 0, 0};
  double nearest_range = 0;  // 0: none seen
};

struct BlendSettings {
  double max_age_s = 0.2;
  pancomp::MuParameters mu;
  double proximity_stop = 0.1, proximity_free = 0.4;
  pancomp::PanSource pan = pancomp::PanSource::compensation;
};

struct Blended {
  Eigen::Vector3d q{0, 0, 0};
  bool blending = false;
  double mu = 1;
  Eigen::Vector3d q_rep{0, 0, 0};  // zero when not blending
};

// task_mu gives the task's weight (it may throw std::invalid_argument, as
// pancomp's blend_weight does for mu_min > mu_max set one at a time: then the
// pure task until they agree).
Blended blend_with_avoidance(const QrepSample* r, int64_t now_utime, const Eigen::Vector3d& q_task,
                             const std::function<double()>& task_mu, const BlendSettings& s);

}  // namespace hibre::servo
