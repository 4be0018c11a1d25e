#include "run/figures.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::supervisor {
namespace {
// What the simulator writes for "no obstacle in the world" (an infinite
// clearance; sim/app/truth_message.cpp): not a distance to report.
constexpr double kNoObstacle = 1e9;
}  // namespace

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
  if (std::isfinite(s.min_clearance) && s.min_clearance < kNoObstacle)
    f_.min_clearance_m = f_.min_clearance_m ? std::min(*f_.min_clearance_m, s.min_clearance)
                                            : s.min_clearance;
  f_.last_utime = s.utime;
  f_.final_distance_from_start_m = std::hypot(s.x - first_->x, s.y - first_->y);
  last_ = s;
  if (desired_) f_.final_feature_error_px = feature_error_px(s.points_px, *desired_);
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

namespace hibre::supervisor {

std::optional<Pixels> desired_points(const mission::Mission& mission) {
  std::optional<Pixels> found;
  for (const auto& t : mission.tasks) {
    const auto it = t.request.args.find("s_star_px");
    if (it == t.request.args.end() || !it->is_array()) continue;
    Pixels p;
    bool ok = true;
    for (const auto& uv : *it) {
      if (!uv.is_array() || uv.size() != 2 || !uv[0].is_number() || !uv[1].is_number()) {
        ok = false;
        break;
      }
      p.push_back({uv[0].get<double>(), uv[1].get<double>()});
    }
    if (ok) found = std::move(p);
  }
  return found;
}

std::optional<double> feature_error_px(const Pixels& dots, const Pixels& desired) {
  if (dots.empty() || dots.size() != desired.size() || dots.size() > 8) return std::nullopt;
  std::vector<size_t> pairing(dots.size());
  for (size_t i = 0; i < pairing.size(); ++i) pairing[i] = i;
  std::optional<double> best;
  do {
    double worst = 0;
    for (size_t i = 0; i < dots.size(); ++i)
      worst = std::max(worst, std::hypot(dots[i][0] - desired[pairing[i]][0],
                                         dots[i][1] - desired[pairing[i]][1]));
    if (!best || worst < *best) best = worst;
  } while (std::next_permutation(pairing.begin(), pairing.end()));
  return best;
}

}  // namespace hibre::supervisor
