#pragma once
// Detection of the wall/floor boundary on one side, in a whole frame:
// Gaussian blur, Canny, HoughLinesP (OpenCV), then each segment is kept when
// it is a boundary of the asked side (its normal toward the wall points left
// or right and up), lies below the horizon, and its gray levels are wall on
// one side and floor on the other: the two sides differ by at least
// min_contrast, and the floor side's gray goes on straight down to the
// bottom of the frame (the floor reaches the robot; the lower edge of a plate
// on a wall has the wall below it, then the floor). The longest boundary
// along its line wins.
#include <optional>

#include "lines/boundary.hpp"
#include "lines/config.hpp"

namespace hibre::lines {

struct Detection {
  PixelLine line;       // fitted to the edge (fit_edge), normal toward the wall
  LineFrame frame;      // its frame, seeded at the candidate's middle
  Extent extent;
  double sign = 1;      // +1: the wall is brighter than the floor
  double contrast = 0;  // |wall - floor| at detection (gray levels)
  double floor_gray = 0;  // the floor side's gray there
  int candidates = 0;   // Hough segments considered
};

// Throws std::invalid_argument on a frame that GrayView::validate refuses.
std::optional<Detection> detect_boundary(const GrayView& img, const LineConfig& c);

// Whether a canonical normalized line is a boundary of `side` that is not
// within min_slope_deg of horizontal or vertical.
bool line_of_side(const ImageLine& l, Side side, double min_slope_deg);

// The share of the pixels in the column below p (from `from_px` under it to
// the frame's bottom, every other row) within `tolerance` of `gray`.
double share_below(const GrayView& img, const Eigen::Vector2d& p, double from_px, double gray, double tolerance);

}  // namespace hibre::lines
