#include "run/figures.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::supervisor {

void FigureMeter::add_truth(const TruthSample& s) {
  if (last_ && s.utime <= last_->utime) return;
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) return;  // not a pose: nothing to measure
  ++f_.samples;
  if (last_) {
    f_.path_length_m += std::hypot(s.x - last_->x, s.y - last_->y);
    if (s.collision && !last_->collision) ++f_.collisions;
  } else {
    first_ = s;
    f_.first_utime = s.utime;
    if (s.collision) ++f_.collisions;
  }
  if (s.collision && !f_.first_collision_utime) {
    f_.first_collision_utime = s.utime;
    f_.first_collision_with = s.collided_with;
  }
  if (std::isfinite(s.min_clearance))
    f_.min_clearance_m = f_.min_clearance_m ? std::min(*f_.min_clearance_m, s.min_clearance)
                                            : s.min_clearance;
  f_.last_utime = s.utime;
  f_.final_distance_from_start_m = std::hypot(s.x - first_->x, s.y - first_->y);
  last_ = s;
  if (pending_frames_.erase(s.utime) != 0) count_frame(s);
  // Frames older than this truth will never find theirs.
  pending_frames_.erase(pending_frames_.begin(), pending_frames_.lower_bound(s.utime));
}

void FigureMeter::add_camera_frame(int64_t utime) {
  if (last_ && last_->utime == utime) {
    count_frame(*last_);
  } else if (!last_ || utime > last_->utime) {
    pending_frames_.insert(utime);
  }
}

void FigureMeter::count_frame(const TruthSample& s) {
  ++f_.camera_frames;
  if (s.n_points <= 0) {
    if (!target_seen_) f_.features_out_of_view_frames.reset();
    return;
  }
  target_seen_ = true;
  const int64_t before = f_.features_out_of_view_frames.value_or(0);
  f_.features_out_of_view_frames = before + (s.n_in_view < s.n_points ? 1 : 0);
}

}  // namespace hibre::supervisor
