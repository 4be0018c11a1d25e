#pragma once
// The line tracker's settings: the camera, the side of the wall, and the
// thresholds of detection (OpenCV), tracking (ViSP's moving edges) and of the
// boundary probes along the line. Plain data; validate() says what is wrong.
#include <optional>
#include <string>

#include "lines/image_line.hpp"

namespace hibre::lines {

enum class Side { left, right };
const char* to_string(Side s);
std::optional<Side> parse_side(const std::string& s);

struct DetectorConfig {
  double blur_sigma = 1.0;      // px, Gaussian blur before Canny (noise)
  double canny_low = 30;        // Canny's hysteresis thresholds (gradient magnitude)
  double canny_high = 90;
  int hough_votes = 30;         // HoughLinesP: accumulator votes
  double hough_min_length = 30; // px: shorter segments are not candidates
  double hough_max_gap = 8;     // px
  double min_slope_deg = 5;     // a boundary is at least this far from horizontal and vertical
  double floor_tolerance = 25;  // gray levels: the floor side's gray goes on down to the frame's bottom...
  double floor_share = 0.7;     // ...in this share of the column below the boundary at least
};

struct ProbeConfig {
  int min_contrast = 30;          // gray levels between the wall and the floor side
  double offset_min = 2;          // px: samples across the line from this distance...
  double offset_max = 4;          // ...to this one, on each side
  double min_run_px = 8;          // px of boundary that count as the boundary going on
  double max_gap_px = 2;          // px of misses inside a run (noise)
  double border_margin_px = 3;    // probes stay this far inside the image
  double horizon_margin_px = 2;   // and this far below the horizon row v0
};

struct TrackConfig {
  int me_range = 20;              // vpMe: search range along the normal (px)
  double me_threshold = 5000;     // vpMe: likelihood threshold
  double me_sample_step = 6;      // vpMe: px between sites
  int me_mask_size = 5;
  int min_sites = 6;              // fewer moving edges than this: lost
  double min_length_px = 30;      // a shorter boundary: lost
  double reinit_ratio = 0.8;      // re-seed the moving edges when they cover less of the boundary
  double end_margin_px = 8;       // end_visible: the far end this far inside the image...
  double end_horizon_margin_px = 20;  // ...and below the horizon row (f h / 20 px: 31 m ahead for hibre2bis)
};

struct LineConfig {
  Intrinsics camera;
  Side side = Side::left;
  DetectorConfig detector;
  ProbeConfig probe;
  TrackConfig track;
};

// "" when usable, else what is wrong (e.g. "camera.px must be > 0").
std::string validate(const LineConfig& c);

}  // namespace hibre::lines
