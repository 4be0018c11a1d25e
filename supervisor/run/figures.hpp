#pragma once
// A run's figures, measured from the simulator's ground truth (and the
// camera frames it published), never from the modules' own claims: path
// length, closest approach to an obstacle, collisions, frames with target
// dots out of view, distance between the first and the last pose.
//
// Pure: the supervisor decodes hibre.ground_truth_t into TruthSample and
// adds the samples of the mission's time span, in order.
#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mission/mission.hpp"

namespace hibre::supervisor {

struct TruthSample {
  int64_t utime = 0;  // simulated time
  double x = 0, y = 0, theta = 0;
  double min_clearance = 0;  // m, footprint to the nearest obstacle
  bool collision = false;
  std::string collided_with;
  int n_points = 0;   // the target's dots, projected
  int n_in_view = 0;  // of which in the image
  std::vector<std::array<double, 2>> points_px;  // their projections (u, v), in view or not
};

using Pixels = std::vector<std::array<double, 2>>;

// The desired image points of a mission: the `s_star_px` argument ([[u, v],
// ...]) of its last task that has one (the servo's GotoObject); nullopt when
// no task has one.
std::optional<Pixels> desired_points(const mission::Mission& mission);

// How far the target's dots are from their desired positions: the largest
// distance (pixels) between a dot's projection (ground truth) and its
// desired point. Dots are paired with desired points so that this largest
// distance is smallest (the target's own order need not be the tracker's);
// near convergence that is the true pairing. nullopt when the counts differ
// or there are no dots (or more than 8, beyond a brute-force pairing).
std::optional<double> feature_error_px(const Pixels& dots, const Pixels& desired);

struct Figures {
  int64_t samples = 0;
  double path_length_m = 0;
  std::optional<double> min_clearance_m;  // none when the world has no obstacle
  int64_t collisions = 0;  // touches: times the footprint went from free to touching
  std::string first_collision_with;
  std::optional<int64_t> first_collision_utime;
  int64_t camera_frames = 0;  // frames matched with the truth of their time
  // Frames in which a dot of the target was out of the image; unset when no
  // frame was matched or the world has no target.
  std::optional<int64_t> features_out_of_view_frames;
  std::optional<double> final_distance_from_start_m;
  std::optional<double> final_feature_error_px;  // set by set_desired_points() and samples
  std::optional<int64_t> first_utime, last_utime;
};

class FigureMeter {
 public:
  // Samples must come in time order; a repeated or older stamp is ignored.
  void add_truth(const TruthSample& sample);
  // A camera frame stamped `utime`. The sim publishes a frame before the
  // truth of the same step, so the frame is matched with the truth stamped
  // the same when it comes (or with the last one, if it came first).
  void add_camera_frame(int64_t utime);
  // The desired points against which final_feature_error_px is measured (at
  // the last sample).
  void set_desired_points(Pixels desired) { desired_ = std::move(desired); }

  const Figures& figures() const { return f_; }
  const std::optional<TruthSample>& last() const { return last_; }
  const std::optional<TruthSample>& first() const { return first_; }

 private:
  void count_frame(const TruthSample& s);

  Figures f_;
  std::optional<TruthSample> first_, last_;
  std::set<int64_t> pending_frames_;
  bool target_seen_ = false;
  std::optional<Pixels> desired_;
};

}  // namespace hibre::supervisor
