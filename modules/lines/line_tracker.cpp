#include "lines/line_tracker.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <visp3/core/vpException.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/me/vpMe.h>
#include <visp3/me/vpMeLine.h>

#include "lines/boundary.hpp"
#include "lines/detector.hpp"

namespace hibre::lines {

namespace {

// A non-owning vpImage over the frame (vpImage's (array, h, w, false)
// constructor; the tracker never writes to it).
vpImage<unsigned char> as_vpimage(const image_codec::GrayView& g) {
  return vpImage<unsigned char>(const_cast<unsigned char*>(g.data), static_cast<unsigned int>(g.height),
                                static_cast<unsigned int>(g.width), false);
}

bool inside(const Eigen::Vector2d& p, int w, int h, double m) {
  return p.x() >= m && p.y() >= m && p.x() <= w - 1 - m && p.y() <= h - 1 - m;
}

}  // namespace

LineTracker::LineTracker(const LineConfig& config) : config_(config), me_(std::make_unique<vpMe>()) {
  if (const std::string e = validate(config); !e.empty()) throw std::invalid_argument("LineTracker: " + e);
  me_->setRange(static_cast<unsigned int>(config.track.me_range));
  me_->setThreshold(config.track.me_threshold);
  me_->setSampleStep(config.track.me_sample_step);
  me_->setMaskSize(static_cast<unsigned int>(config.track.me_mask_size));
  me_->setMaskNumber(180);
}

LineTracker::~LineTracker() = default;

void LineTracker::reset() {
  state_ = LineState::detecting;
  me_line_.reset();
  not_found_.clear();
}

bool LineTracker::start_moving_edges(const image_codec::GrayView& frame, const Eigen::Vector2d& far,
                                     const Eigen::Vector2d& near) {
  vpImage<unsigned char> I = as_vpimage(frame);
  auto line = std::make_unique<vpMeLine>();
  line->setMe(me_.get());
  line->setDisplay(vpMeSite::NONE);
  line->computeRhoSignFromIntensity(false);  // hibre orients the line itself
  // Two points a little inside the boundary's ends: ViSP's (i, j) is (v, u).
  const Eigen::Vector2d d = (far - near).normalized() * 2.0;
  const vpImagePoint ip1((far - d).y(), (far - d).x()), ip2((near + d).y(), (near + d).x());
  try {
    line->initTracking(I, ip1, ip2);
  } catch (const vpException&) {
    return false;
  }
  me_line_ = std::move(line);
  return true;
}

std::string LineTracker::measure(const image_codec::GrayView& frame, const PixelLine& line, const Eigen::Vector2d& seed,
                                 double seed_range, LineOutput& out) {
  const ProbeConfig& pc = config_.probe;
  const TrackConfig& tc = config_.track;
  const double threshold = std::max(contrast_ / 2, pc.min_contrast / 2.0);
  // The guess (the moving edges' line, or the detector's) is good to a few
  // pixels: fit the edge over its own segment first, then find the
  // boundary's extent along the fitted line, and fit again over all of it.
  LineFrame f = line_frame(line, seed);
  Extent guess;
  guess.found = true;
  guess.area = probe_interval(f, frame.width, frame.height, config_.camera.v0, pc);
  guess.s_near = std::max(-seed_range, guess.area.lo);
  guess.s_far = std::min(seed_range, guess.area.hi);
  if (guess.s_far - guess.s_near < 2 * tc.min_sites) return "out_of_view";
  std::optional<EdgeFit> fit = fit_edge(frame, f, guess, sign_, 6, 2.0, tc.min_sites);
  if (!fit) return "too_few_edges";
  f = line_frame(fit->line, seed);
  Extent e = find_extent(frame, f, sign_, threshold, config_.camera.v0, pc, seed_range);
  if (!e.found) return "no_contrast";
  fit = fit_edge(frame, f, e, sign_, 4, 1.0, tc.min_sites);
  if (!fit) return "too_few_edges";
  f = line_frame(fit->line, f.at((e.s_near + e.s_far) / 2));
  e = find_extent(frame, f, sign_, threshold, config_.camera.v0, pc, e.length / 2 + 1);
  if (!e.found) return "no_contrast";
  const std::optional<ImageLine> nl = normalized_line(fit->line.A, fit->line.B, fit->line.C, config_.camera);
  if (!nl || !line_of_side(*nl, config_.side, config_.detector.min_slope_deg)) return "wrong_side";
  if (e.length < tc.min_length_px) {
    // The boundary runs out of the frame (the probe area is short) or is cut short.
    return e.area.hi - e.area.lo < tc.min_length_px ? "out_of_view" : "too_short";
  }
  out.valid = true;
  out.line = *nl;
  out.pixel = pixel_line(*nl, config_.camera);
  out.far = refine_end(frame, f, e, sign_, floor_gray_ + sign_ * contrast_ / 2, 6.0)
                .value_or(close_far_end(frame, f, e, sign_, threshold));
  out.near = e.near;
  out.fit_rms_px = fit->rms_px;
  out.contrast = contrast_;
  // The wall's end: the boundary stops inside the image, with line left
  // beyond it in the probe area, short of the horizon.
  out.end_visible = e.area.hi - e.s_far > tc.end_margin_px &&
                    inside(e.far, frame.width, frame.height, tc.end_margin_px) &&
                    e.far.y() > config_.camera.v0 + tc.end_horizon_margin_px;
  // Keep the moving edges on the whole boundary: re-seed them when they
  // cover less of it than reinit_ratio (they grow by a few sites a frame),
  // or when fewer than half the sites they would have there are left (ViSP
  // drops a site that failed once, e.g. behind an obstacle, for good).
  if (me_line_) {
    vpImagePoint i1, i2;
    me_line_->getExtremities(i1, i2);
    const double covered = std::hypot(i1.get_u() - i2.get_u(), i1.get_v() - i2.get_v());
    const double expected_sites = e.length / tc.me_sample_step;
    if (covered < tc.reinit_ratio * e.length || me_line_->numberOfSignal() < 0.5 * expected_sites)
      start_moving_edges(frame, e.far, e.near);
  }
  return "";
}

std::string LineTracker::track(const image_codec::GrayView& frame, LineOutput& out) {
  PixelLine line;
  Eigen::Vector2d seed;
  double range = 0;
  try {
    vpImage<unsigned char> I = as_vpimage(frame);
    me_line_->track(I);
    if (me_line_->numberOfSignal() < static_cast<unsigned int>(config_.track.min_sites)) return "too_few_edges";
    // ViSP's line: a i + b j + c = 0 with (i, j) = (v, u).
    const double A = me_line_->getB(), B = me_line_->getA(), C = me_line_->getC();
    const double n = std::hypot(A, B);
    if (!(n > 0)) return "not_found";
    line = {A / n, B / n, C / n};
    if (line.B > 0) line = {-line.A, -line.B, -line.C};  // normal up, as the probes expect
    vpImagePoint i1, i2;
    me_line_->getExtremities(i1, i2);
    seed = Eigen::Vector2d((i1.get_u() + i2.get_u()) / 2, (i1.get_v() + i2.get_v()) / 2);
    range = std::hypot(i1.get_u() - i2.get_u(), i1.get_v() - i2.get_v()) / 2 + 1;
  } catch (const vpException&) {
    return "not_found";  // the moving edges found too few points
  }
  if (std::string why = measure(frame, line, seed, range, out); !why.empty()) return why;
  out.state = state_;
  out.sites = static_cast<int>(me_line_->numberOfSignal());
  return "";
}

namespace {

bool same_pixels(const image_codec::GrayView& f, const std::vector<uint8_t>& pixels, int width) {
  if (f.width != width || pixels.size() != static_cast<size_t>(f.width) * static_cast<size_t>(f.height))
    return false;
  const size_t w = static_cast<size_t>(f.width);
  for (int v = 0; v < f.height; ++v)
    if (std::memcmp(f.row(v), pixels.data() + static_cast<size_t>(v) * w, w) != 0) return false;
  return true;
}

}  // namespace

LineOutput LineTracker::detect(const image_codec::GrayView& frame) {
  if (!not_found_.empty() && same_pixels(frame, not_found_, not_found_width_)) {
    LineOutput out;  // what the search would say again
    out.state = state_;
    return out;
  }
  ++searches_;
  LineOutput out = search(frame);
  if (out.state == LineState::tracking) {
    not_found_.clear();
    return out;
  }
  const size_t w = static_cast<size_t>(frame.width);
  not_found_.resize(w * static_cast<size_t>(frame.height));
  for (int v = 0; v < frame.height; ++v) std::memcpy(not_found_.data() + static_cast<size_t>(v) * w, frame.row(v), w);
  not_found_width_ = frame.width;
  return out;
}

LineOutput LineTracker::search(const image_codec::GrayView& frame) {
  LineOutput out;
  out.state = state_;
  const std::optional<Detection> det = detect_boundary(frame, config_);
  if (!det) return out;
  sign_ = det->sign;
  contrast_ = det->contrast;
  floor_gray_ = det->floor_gray;
  if (!start_moving_edges(frame, det->extent.far, det->extent.near)) return out;
  LineOutput m;
  const Eigen::Vector2d mid = (det->extent.far + det->extent.near) / 2;
  if (!measure(frame, det->line, mid, det->extent.length / 2 + 1, m).empty()) {
    me_line_.reset();
    return out;
  }
  state_ = LineState::tracking;
  m.state = state_;
  m.detected_this_frame = true;
  m.sites = static_cast<int>(me_line_->numberOfSignal());
  return m;
}

LineOutput LineTracker::process(const image_codec::GrayView& frame, double stamp_s) {
  frame.validate("LineTracker::process");
  if (!std::isfinite(stamp_s) || (have_stamp_ && stamp_s <= last_stamp_))
    throw std::invalid_argument("LineTracker::process: stamp " + std::to_string(stamp_s) +
                                " does not increase (last " + std::to_string(last_stamp_) + ")");
  last_stamp_ = stamp_s;
  have_stamp_ = true;
  if (state_ != LineState::tracking) return detect(frame);
  LineOutput out;
  const std::string why = track(frame, out);
  if (why.empty()) return out;
  // Lost: the whole frame is searched at once, so that a pan faster than the
  // moving edges' range costs no frame (the loss is reported all the same).
  state_ = LineState::lost;
  me_line_.reset();
  out = detect(frame);
  out.lost_this_frame = true;
  out.reason = why;
  return out;
}

}  // namespace hibre::lines
