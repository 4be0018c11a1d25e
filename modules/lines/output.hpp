#pragma once
// What the line tracker says about one frame (the module encodes it as line_t).
#include <string>

#include <Eigen/Core>

#include "lines/image_line.hpp"

namespace hibre::lines {

enum class LineState { detecting, tracking, lost };
inline const char* to_string(LineState s) {
  switch (s) {
    case LineState::detecting: return "detecting";
    case LineState::tracking: return "tracking";
    case LineState::lost: return "lost";
  }
  return "?";
}

struct LineOutput {
  LineState state = LineState::detecting;
  bool valid = false;           // measured in this frame
  ImageLine line;               // canonical, normalized (README's conventions)
  PixelLine pixel;              // the same in pixels
  Eigen::Vector2d far{0, 0};    // (u1, v1): the end nearer the horizon
  Eigen::Vector2d near{0, 0};   // (u2, v2)
  bool end_visible = false;     // the wall's end is seen, at `far`
  bool detected_this_frame = false;
  bool lost_this_frame = false;
  std::string reason;           // why it was lost (with lost_this_frame)
  int sites = 0;                // moving edges that found the boundary
  double contrast = 0;          // |wall - floor| gray levels, as detected
  double fit_rms_px = 0;        // residual of the edge points to the line
};

}  // namespace hibre::lines
