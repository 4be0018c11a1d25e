#include "lines/detector.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace hibre::lines {

namespace {
// Rows above the horizon that the edge search sees (and keeps no edge in):
// the gradients at the horizon's row need its neighbours.
constexpr int kRowsAboveHorizon = 4;
}  // namespace

bool line_of_side(const ImageLine& l, Side side, double min_slope_deg) {
  const double m = std::sin(min_slope_deg * M_PI / 180);
  const double c = std::cos(l.theta), s = std::sin(l.theta);
  if (!(s <= -m)) return false;       // the wall's side is up; not (nearly) vertical
  if (std::abs(c) < m) return false;  // nearly horizontal: no side to tell
  return side == Side::left ? c < 0 : c > 0;
}

double share_below(const GrayView& img, const Eigen::Vector2d& p, double from_px, double gray, double tolerance) {
  const int u = std::clamp(static_cast<int>(std::lround(p.x())), 0, img.width - 1);
  int in = 0, n = 0;
  for (int v = static_cast<int>(std::ceil(p.y() + from_px)); v < img.height; v += 2, ++n)
    if (std::abs(img.at(u, v) - gray) <= tolerance) ++in;
  return n > 0 ? static_cast<double>(in) / n : 1.0;
}

std::optional<Detection> detect_boundary(const GrayView& img, const LineConfig& c) {
  img.validate("detect_boundary");
  const DetectorConfig& d = c.detector;
  const cv::Mat frame(img.height, img.width, CV_8UC1, const_cast<uint8_t*>(img.data),
                      static_cast<size_t>(img.stride));  // read only
  // The floor, hence the boundary, lies below the horizon row v0 (the camera
  // has no tilt): the edges are searched from there down only, half a frame
  // (the blur still reads the rows above: the view is a part of the frame).
  // The rows just above stay in for Canny's gradients at the first kept row.
  const int keep_from = std::clamp(static_cast<int>(std::ceil(c.camera.v0)), 0, img.height - 1);
  const int top = std::max(0, keep_from - kRowsAboveHorizon);
  const cv::Mat view = frame.rowRange(top, img.height);
  cv::Mat smooth, edges;
  if (d.blur_sigma > 0)
    cv::GaussianBlur(view, smooth, cv::Size(0, 0), d.blur_sigma);
  else
    smooth = view;
  cv::Canny(smooth, edges, d.canny_low, d.canny_high);
  edges.rowRange(0, keep_from - top).setTo(0);  // above the horizon: no floor there
  std::vector<cv::Vec4i> segments;
  cv::HoughLinesP(edges, segments, 1, M_PI / 180, d.hough_votes, d.hough_min_length, d.hough_max_gap);
  for (cv::Vec4i& sg : segments) {  // back to the frame's rows
    sg[1] += top;
    sg[3] += top;
  }

  std::optional<Detection> best;
  for (const cv::Vec4i& sg : segments) {
    const Eigen::Vector2d a(sg[0], sg[1]), b(sg[2], sg[3]);
    // A floor line lies below the horizon (it may run up to it, far away).
    if ((a.y() + b.y()) / 2 <= c.camera.v0 + c.probe.horizon_margin_px + c.probe.offset_max) continue;
    const Eigen::Vector2d dir = (b - a).normalized();
    // The pixel line through the segment, then canonical (normal up).
    const std::optional<ImageLine> nl = normalized_line(-dir.y(), dir.x(), dir.y() * a.x() - dir.x() * a.y(), c.camera);
    if (!nl || !line_of_side(*nl, c.side, d.min_slope_deg)) continue;
    const PixelLine pl = pixel_line(*nl, c.camera);
    const LineFrame f = line_frame(pl, (a + b) / 2);
    const double contrast = signed_contrast(img, f, 0, c.probe);
    if (std::abs(contrast) < c.probe.min_contrast) continue;
    const double sign = contrast > 0 ? 1.0 : -1.0;
    const double floor_side = floor_side_gray(img, f, 0, c.probe);
    if (share_below(img, f.at(0), c.probe.offset_max + 1, floor_side, d.floor_tolerance) < d.floor_share) continue;
    const Extent e = find_extent(img, f, sign, std::abs(contrast) / 2, c.camera.v0, c.probe, (b - a).norm() / 2);
    if (!e.found || e.length < d.hough_min_length) continue;
    if (best && best->extent.length >= e.length) continue;
    Detection det;
    det.line = pl;
    det.frame = f;
    det.extent = e;
    det.sign = sign;
    det.contrast = std::abs(contrast);
    det.floor_gray = floor_side;
    best = det;
  }
  if (!best) return best;
  best->candidates = static_cast<int>(segments.size());
  // The Hough segment's line is good to a pixel; fit the edge itself.
  if (auto fit = fit_edge(img, best->frame, best->extent, best->sign, 4, 2.0, 5)) {
    best->line = fit->line;
    best->frame = line_frame(fit->line, best->frame.at((best->extent.s_near + best->extent.s_far) / 2));
    const Extent e = find_extent(img, best->frame, best->sign, best->contrast / 2, c.camera.v0, c.probe,
                                 best->extent.length / 2);
    if (e.found) best->extent = e;
  }
  return best;
}

}  // namespace hibre::lines
