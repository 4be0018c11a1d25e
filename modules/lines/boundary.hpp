#pragma once
// Probes of the wall/floor boundary along a line in pixels: the contrast
// across the line (wall side minus floor side) at each pixel along it, the
// extent of the boundary (where those probes stop finding it: the near end,
// the far end, the wall's end), and a sub-pixel fit of the line to the edge.
// Plain functions of a gray frame; no state.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lines/config.hpp"
#include "lines/image_line.hpp"
#include "image_codec/gray_view.hpp"

namespace hibre::lines {

using image_codec::GrayView;

// A line in pixels with its frame of reference: the unit normal n = (A, B)
// toward the wall side, the unit direction t toward the far end (up in the
// image, t.y() < 0 unless the line is horizontal), and the foot point p0.
struct LineFrame {
  Eigen::Vector2d n, t, p0;
  Eigen::Vector2d at(double s) const { return p0 + s * t; }
  double along(const Eigen::Vector2d& p) const { return t.dot(p - p0); }
};
// The frame of `line` with p0 the foot of `seed` on it.
LineFrame line_frame(const PixelLine& line, const Eigen::Vector2d& seed);

// Mean gray on the wall side (offsets offset_min..offset_max along n) minus
// the floor side, with bilinear samples. The point must lie in the probe area.
double signed_contrast(const GrayView& img, const LineFrame& f, double s, const ProbeConfig& c);
// The floor side's mean alone (the detector checks it against the floor).
double floor_side_gray(const GrayView& img, const LineFrame& f, double s, const ProbeConfig& c);

// The s-interval of the line inside the probe area: border_margin_px inside
// the image and horizon_margin_px below the horizon row v0. Empty (lo > hi)
// when the line misses it.
struct Interval {
  double lo = 1, hi = 0;
  bool empty() const { return lo > hi; }
};
Interval probe_interval(const LineFrame& f, int width, int height, double v0, const ProbeConfig& c);

struct Extent {
  bool found = false;
  double s_near = 0, s_far = 0;   // along the line frame's t
  Eigen::Vector2d near, far;      // pixels
  double length = 0;              // s_far - s_near
  int hits = 0;                   // probes (1 px apart) that found the boundary
  Interval area;                  // where the probes ran
};

// The boundary along the line around its seed (s = 0): probes 1 px apart
// over the probe area, a hit when the signed contrast times `sign` is at
// least `threshold`. Hits form runs (gaps up to max_gap_px); the run at or
// nearest to the seed is the boundary, joined by every run of at least
// min_run_px further along either way (a boundary hidden by an obstacle in
// between goes on behind it). Not found when no run is near enough
// (within max_seed_px of the seed).
Extent find_extent(const GrayView& img, const LineFrame& f, double sign, double threshold, double v0,
                   const ProbeConfig& c, double max_seed_px);

// Sub-pixel edge points on the boundary (the mid-gray crossing of the profile
// across the line, within +-range px) every `step` px of the extent, and the
// line fitted to them (cv::fitLine, Huber). Nothing when fewer than
// min_points were found.
struct EdgeFit {
  PixelLine line;
  int points = 0;
  double rms_px = 0;  // residual of the points to the fitted line
};
std::optional<EdgeFit> fit_edge(const GrayView& img, const LineFrame& f, const Extent& e, double sign,
                                int range, double step, int min_points);

// The far end of a found extent, closer: the side samples of the probes
// (offset_min..offset_max across the line) still see the boundary a little
// past its end when what lies beyond meets the line at a slant; probes with
// samples at 1-2 px, every 0.25 px from 4 px before the far end, stop nearer
// to it. The probes' far end when none of them finds the boundary.
Eigen::Vector2d close_far_end(const GrayView& img, const LineFrame& f, const Extent& e, double sign,
                              double threshold);

// The wall's end, refined: with a camera that has no roll or tilt (hibre's
// pans only), the wall's end is a vertical edge in the image. In the rows 2
// to 5 px above the far end, the wall's gray gives way to something else at
// that edge's u (the crossing of `mid_gray`, between wall and floor); the end
// is the line's point at that u. Nothing when no such edge is found within
// search_px of the far end (e.g. the end is hidden, or what lies beyond has
// the wall's gray): the probes' far end stands then.
std::optional<Eigen::Vector2d> refine_end(const GrayView& img, const LineFrame& f, const Extent& e, double sign,
                                          double mid_gray, double search_px);

}  // namespace hibre::lines
