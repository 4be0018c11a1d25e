#pragma once
// What the tracker reports for each frame: the features poster's content.
#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace hibre::tracker {

enum class TrackerState : uint8_t {
  detecting,  // no target yet (or after reset): searching the whole frame
  tracking,   // all 4 dots tracked in this frame
  lost,       // had the target, lost it; searching the whole frame to re-detect
};

// Why a point is (in)valid in this frame.
enum class PointStatus : uint8_t {
  ok,
  not_detected,  // no target: detecting, or lost in an earlier frame
  not_found,     // no dark blob in the search window
  out_of_image,  // the blob touches the image border (partly outside)
  merged,        // two dots' blobs overlap, or a dot joined a larger dark region
  size_jump,     // pixel count changed too much since the last frame
  shape_jump,    // no longer a filled ellipse, or not surrounded by the plate
  low_contrast,  // dot and plate too close in gray level
};

const char* to_string(TrackerState s);
const char* to_string(PointStatus s);

// Inclusive pixel rectangle.
struct PixelRect {
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;
  bool empty() const { return u_min > u_max || v_min > v_max; }
  int width() const { return u_max - u_min + 1; }
  int height() const { return v_max - v_min + 1; }
};

struct TrackedPoint {
  Eigen::Vector2d pixel{0, 0};       // (u, v): column, row; pixel centres at integers (as ViSP)
  Eigen::Vector2d normalized{0, 0};  // (x, y) = ((u - u0) / px, (v - v0) / py)
  bool valid = false;
  // In [0, 1]: contrast term x shape term x consistency with the Kalman
  // prediction (see tracker.cpp); 0 when invalid.
  double quality = 0;
  PointStatus status = PointStatus::not_detected;
  int pixel_count = 0;               // pixels darker than the threshold
  PixelRect window;                  // search window of this frame (empty after a full-frame search)
};

struct TrackerOutput {
  double stamp = 0;                  // the frame's stamp, seconds
  TrackerState state = TrackerState::detecting;
  // Ordered as detected: top-left, top-right, bottom-right, bottom-left in the
  // image; each keeps its identity while tracked. When not valid, `pixel` is
  // the last estimate (Kalman prediction) or zero if none.
  std::array<TrackedPoint, 4> points;
  Eigen::Vector2d cog_pixel{0, 0};   // mean of the 4 points
  Eigen::Vector2d cog_normalized{0, 0};
  bool cog_valid = false;            // all 4 points valid
  bool detected_this_frame = false;  // the target was (re-)detected in this frame
  bool lost_this_frame = false;      // tracking was lost in this frame (see reason)
  std::string reason;                // e.g. "dot 2: out_of_image"; empty when tracking
  uint64_t detections = 0;           // successful detections since construction or reset
};

}  // namespace hibre::tracker
