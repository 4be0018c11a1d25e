#pragma once
// The 4-dot target tracker (paper, Section II, with the Kalman-driven search
// window of its Section VII): detect in the whole frame, then track each dot
// in a window predicted by a constant-velocity Kalman filter, detect loss and
// re-detect. A pure core: frames and their stamps in, TrackerOutput out.
//
// States: detecting -> (target found) -> tracking -> (any dot lost) -> lost
// -> (found again) -> tracking. Detecting and lost both search the whole
// frame on every frame; `reset` returns to detecting.
#include <array>
#include <vector>

#include "tracker/blob_finder.hpp"
#include "tracker/config.hpp"
#include "tracker/detector.hpp"
#include "image_codec/gray_view.hpp"
#include "tracker/kalman.hpp"
#include "tracker/output.hpp"

namespace hibre::tracker {

using image_codec::GrayView;  // the frames the core reads (libs/image_codec)

class TargetTracker {
 public:
  explicit TargetTracker(const TrackerConfig& config);  // throws std::invalid_argument on a bad config

  // One frame. Stamps (seconds) must increase strictly; a bad frame or stamp
  // throws std::invalid_argument and leaves the tracker unchanged.
  TrackerOutput process(const GrayView& frame, double stamp);

  void reset();
  TrackerState state() const { return state_; }
  const TrackerConfig& config() const { return cfg_; }

 private:
  struct Dot {
    ConstantVelocityKalman filter;
    int pixel_count = 0;
    double bright = 0, dark = 0, half_extent = 0;
  };
  struct Measured {
    Blob blob;
    PointStatus status = PointStatus::not_found;
    PixelRect window;
    std::vector<Blob> candidates;  // blobs of plausible size in the window, nearest first (at most 4)
  };

  Measured measure_dot(const GrayView& frame, const Dot& dot);
  PointStatus classify(const Blob& b) const;
  void resolve_shared_blobs(const GrayView& frame, std::array<Measured, 4>& m) const;
  void track(const GrayView& frame, double dt, TrackerOutput& out);
  void detect(const GrayView& frame, TrackerOutput& out);
  void fill_point(TrackedPoint& p, const Eigen::Vector2d& pixel) const;
  double quality(const Blob& b, double mahalanobis2) const;
  void finish(TrackerOutput& out) const;

  TrackerConfig cfg_;
  TargetDetector detector_;
  BlobFinder finder_;
  TrackerState state_ = TrackerState::detecting;
  std::array<Dot, 4> dots_;
  bool has_stamp_ = false;
  double last_stamp_ = 0;
  uint64_t detections_ = 0;
};

}  // namespace hibre::tracker
