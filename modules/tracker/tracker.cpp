#include "tracker/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hibre::tracker {

const char* to_string(TrackerState s) {
  switch (s) {
    case TrackerState::detecting: return "detecting";
    case TrackerState::tracking: return "tracking";
    case TrackerState::lost: return "lost";
  }
  return "?";
}

const char* to_string(PointStatus s) {
  switch (s) {
    case PointStatus::ok: return "ok";
    case PointStatus::not_detected: return "not_detected";
    case PointStatus::not_found: return "not_found";
    case PointStatus::out_of_image: return "out_of_image";
    case PointStatus::merged: return "merged";
    case PointStatus::size_jump: return "size_jump";
    case PointStatus::shape_jump: return "shape_jump";
    case PointStatus::low_contrast: return "low_contrast";
  }
  return "?";
}

namespace {

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.u_min <= b.u_max && b.u_min <= a.u_max && a.v_min <= b.v_max && b.v_min <= a.v_max;
}

}  // namespace

TargetTracker::TargetTracker(const TrackerConfig& config) : cfg_(config), detector_(config.detector) {
  validate(cfg_);
}

void TargetTracker::reset() {
  state_ = TrackerState::detecting;
  has_stamp_ = false;
  detections_ = 0;
}

TrackerOutput TargetTracker::process(const GrayView& frame, double stamp) {
  frame.validate("TargetTracker::process");
  if (!std::isfinite(stamp)) throw std::invalid_argument("TargetTracker::process: stamp is not finite");
  if (has_stamp_ && !(stamp > last_stamp_)) {
    throw std::invalid_argument("TargetTracker::process: stamp " + std::to_string(stamp) +
                                " does not follow the previous one (" + std::to_string(last_stamp_) + ")");
  }
  TrackerOutput out;
  out.stamp = stamp;
  const double dt = stamp - last_stamp_;
  has_stamp_ = true;
  last_stamp_ = stamp;
  if (state_ == TrackerState::tracking) {
    track(frame, dt, out);
  } else {
    detect(frame, out);
  }
  finish(out);
  return out;
}

void TargetTracker::detect(const GrayView& frame, TrackerOutput& out) {
  const std::optional<Detection> d = detector_.detect(frame);
  if (!d) {
    out.state = state_;  // detecting or lost: keep searching
    for (size_t k = 0; k < 4; ++k) {
      if (state_ == TrackerState::lost) fill_point(out.points[k], dots_[k].filter.position());
      out.points[k].status = PointStatus::not_detected;
    }
    return;
  }
  for (size_t k = 0; k < 4; ++k) {
    const Blob& b = d->dots[k];
    Dot& dot = dots_[k];
    dot.filter.reset(b.centroid, cfg_.measurement_sigma, cfg_.initial_velocity_sigma);
    dot.pixel_count = b.pixel_count;
    dot.bright = b.bright;
    dot.dark = b.dark;
    dot.half_extent = std::max(b.box.width(), b.box.height()) / 2.0;
    TrackedPoint& p = out.points[k];
    fill_point(p, b.centroid);
    p.valid = true;
    p.status = PointStatus::ok;
    p.pixel_count = b.pixel_count;
    p.quality = quality(b, 0.0);
  }
  state_ = TrackerState::tracking;
  out.state = state_;
  out.detected_this_frame = true;
  ++detections_;
}

TargetTracker::Measured TargetTracker::measure_dot(const GrayView& frame, const Dot& dot) {
  Measured m;
  const Eigen::Vector2d c = dot.filter.position();
  const Eigen::Matrix2d P = dot.filter.position_covariance();
  const double sigma = std::sqrt(std::max(P(0, 0), P(1, 1)));
  const double half_min = dot.half_extent + cfg_.window_margin;
  const double half = std::clamp(half_min + cfg_.window_sigmas * sigma, half_min,
                                 std::max<double>(cfg_.max_window_half, half_min));
  const int threshold = static_cast<int>(std::lround((dot.bright + dot.dark) / 2));
  // One retry with a larger window centred on the blob, for a dot that moved
  // faster than predicted and left the window partly.
  Eigen::Vector2d centre = c;
  double h = half;
  for (int attempt = 0; attempt < 2; ++attempt) {
    m.window = {static_cast<int>(std::floor(centre.x() - h)), static_cast<int>(std::floor(centre.y() - h)),
                static_cast<int>(std::ceil(centre.x() + h)), static_cast<int>(std::ceil(centre.y() + h))};
    if (m.window.u_max < 0 || m.window.v_max < 0 || m.window.u_min >= frame.width ||
        m.window.v_min >= frame.height) {
      m.status = PointStatus::out_of_image;  // predicted outside the frame
      return m;
    }
    const auto& blobs = finder_.find(frame, m.window, threshold, 1);
    // Nearest blob of plausible size; else report why the nearest one fails.
    const Blob* best = nullptr;
    const Blob* nearest = nullptr;
    m.candidates.clear();
    for (const Blob& b : blobs) {
      const double dist = (b.centroid - c).squaredNorm();
      if (!nearest || dist < (nearest->centroid - c).squaredNorm()) nearest = &b;
      const double ratio = static_cast<double>(b.pixel_count) / dot.pixel_count;
      if (ratio > cfg_.max_area_change || ratio < 1 / cfg_.max_area_change) continue;
      m.candidates.push_back(b);
      if (!best || dist < (best->centroid - c).squaredNorm()) best = &b;
    }
    std::sort(m.candidates.begin(), m.candidates.end(), [&c](const Blob& a, const Blob& b) {
      return (a.centroid - c).squaredNorm() < (b.centroid - c).squaredNorm();
    });
    if (m.candidates.size() > 4) m.candidates.resize(4);
    if (!nearest) {
      // Nothing in a window that the image's edge cuts: the dot left through it.
      const bool at_edge = m.window.u_min < 0 || m.window.v_min < 0 || m.window.u_max > frame.width - 1 ||
                           m.window.v_max > frame.height - 1;
      m.status = at_edge ? PointStatus::out_of_image : PointStatus::not_found;
      return m;
    }
    if (!best) {
      m.blob = *nearest;
      m.status = nearest->touches_window_border ? PointStatus::merged : PointStatus::size_jump;
      if (nearest->touches_image_border) m.status = PointStatus::out_of_image;
      if (m.status != PointStatus::merged || attempt == 1) return m;
      centre = nearest->centroid;  // maybe just big in a small window: look again
      h = std::min<double>(2 * h, std::max<double>(cfg_.max_window_half, half_min));
      continue;
    }
    m.blob = *best;
    if (best->touches_window_border && !best->touches_image_border && attempt == 0) {
      centre = best->centroid;
      h = std::min<double>(2 * h, std::max<double>(cfg_.max_window_half, half_min));
      continue;
    }
    m.status = classify(*best);
    return m;
  }
  return m;
}

PointStatus TargetTracker::classify(const Blob& b) const {
  if (b.touches_image_border) return PointStatus::out_of_image;
  if (b.touches_window_border) return PointStatus::merged;
  if (b.bright - b.dark < cfg_.detector.min_contrast) return PointStatus::low_contrast;
  if (b.fill_ratio < cfg_.min_fill_ratio || b.fill_ratio > cfg_.max_fill_ratio || b.enclosure < cfg_.min_enclosure)
    return PointStatus::shape_jump;
  return PointStatus::ok;
}

// Two dots took one blob: the target moved by more than half its dot spacing
// from the prediction (typically right after a detection, when the velocity
// is not known yet), and each dot's nearest blob is a neighbour's. The
// one-to-one assignment of dots to the candidate blobs of their windows with
// the least sum of squared distances to the predictions undoes that: a common
// shift costs less when every dot takes its own blob.
void TargetTracker::resolve_shared_blobs(const GrayView& frame, std::array<Measured, 4>& m) const {
  bool shared = false;
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = i + 1; j < 4; ++j) {
      shared = shared || (m[i].blob.pixel_count > 0 && m[j].blob.pixel_count > 0 &&
                          overlap(m[i].blob.box, m[j].blob.box));
    }
  }
  if (!shared) return;
  // With no one-to-one assignment, a dot predicted beyond the image's edge has
  // left it and the blob it took is a neighbour's: give that blob back.
  auto release_outside = [&] {
    for (size_t k = 0; k < 4; ++k) {
      const Eigen::Vector2d p = dots_[k].filter.position();
      if (p.x() < 0 || p.y() < 0 || p.x() > frame.width - 1 || p.y() > frame.height - 1) {
        m[k].blob = Blob{};
        m[k].status = PointStatus::out_of_image;
      }
    }
  };
  for (const Measured& x : m) {
    if (x.candidates.empty()) return release_outside();  // a dot with nothing to take: it is lost anyway
  }
  std::array<size_t, 4> pick{}, best{};
  double best_cost = -1;
  // At most 4^4 assignments.
  for (pick[0] = 0; pick[0] < m[0].candidates.size(); ++pick[0]) {
    for (pick[1] = 0; pick[1] < m[1].candidates.size(); ++pick[1]) {
      for (pick[2] = 0; pick[2] < m[2].candidates.size(); ++pick[2]) {
        for (pick[3] = 0; pick[3] < m[3].candidates.size(); ++pick[3]) {
          bool distinct = true;
          double cost = 0;
          for (size_t i = 0; i < 4 && distinct; ++i) {
            const Blob& bi = m[i].candidates[pick[i]];
            cost += (bi.centroid - dots_[i].filter.position()).squaredNorm();
            for (size_t j = 0; j < i; ++j) distinct = distinct && !overlap(bi.box, m[j].candidates[pick[j]].box);
          }
          if (distinct && (best_cost < 0 || cost < best_cost)) {
            best_cost = cost;
            best = pick;
          }
        }
      }
    }
  }
  if (best_cost < 0) return release_outside();
  for (size_t k = 0; k < 4; ++k) {
    m[k].blob = m[k].candidates[best[k]];
    m[k].status = classify(m[k].blob);
  }
}

void TargetTracker::track(const GrayView& frame, double dt, TrackerOutput& out) {
  std::array<Measured, 4> m;
  for (size_t k = 0; k < 4; ++k) {
    dots_[k].filter.predict(dt, cfg_.acceleration_psd);
    m[k] = measure_dot(frame, dots_[k]);
  }
  resolve_shared_blobs(frame, m);
  // A dot's blob that covers the predicted position of another dot which found
  // no blob of its own (the two have become one blob), or two dots on one blob
  // or on touching blobs: merged. A neighbour's blob over a dot's prediction is
  // no merge when that dot found its own: the target moved by about one
  // spacing, as after a detection (zero velocity) with a fast camera.
  std::array<bool, 4> own{};
  for (size_t j = 0; j < 4; ++j) own[j] = m[j].status == PointStatus::ok;
  for (size_t i = 0; i < 4; ++i) {
    if (m[i].blob.pixel_count == 0) continue;
    for (size_t j = 0; j < 4; ++j) {
      const Eigen::Vector2d p = dots_[j].filter.position();
      const PixelRect& b = m[i].blob.box;
      if (j != i && !own[j] && p.x() >= b.u_min && p.x() <= b.u_max && p.y() >= b.v_min && p.y() <= b.v_max) {
        m[i].status = m[j].status = PointStatus::merged;
      }
    }
  }
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = i + 1; j < 4; ++j) {
      if (m[i].status == PointStatus::ok && m[j].status == PointStatus::ok &&
          overlap(m[i].blob.box, m[j].blob.box)) {
        m[i].status = m[j].status = PointStatus::merged;
      }
    }
  }
  bool all_ok = std::all_of(m.begin(), m.end(), [](const Measured& x) { return x.status == PointStatus::ok; });
  if (all_ok) {
    const std::array<Eigen::Vector2d, 4> q{m[0].blob.centroid, m[1].blob.centroid, m[2].blob.centroid,
                                           m[3].blob.centroid};
    if (!is_convex_quad(q)) {  // a dot latched onto a wrong blob
      for (auto& x : m) x.status = PointStatus::shape_jump;
      all_ok = false;
      out.reason = "target: the 4 points are no longer a convex quadrilateral";
    }
  }
  for (size_t k = 0; k < 4; ++k) {
    TrackedPoint& p = out.points[k];
    p.window = m[k].window;
    p.status = m[k].status;
    p.pixel_count = m[k].blob.pixel_count;
    if (m[k].status != PointStatus::ok) {
      fill_point(p, dots_[k].filter.position());
      if (out.reason.empty()) out.reason = "dot " + std::to_string(k) + ": " + to_string(m[k].status);
      continue;
    }
    const Blob& b = m[k].blob;
    fill_point(p, b.centroid);
    p.valid = true;
    if (all_ok) {
      Dot& dot = dots_[k];
      const double d2 = dot.filter.update(b.centroid, cfg_.measurement_sigma);
      dot.pixel_count = b.pixel_count;
      dot.bright = b.bright;
      dot.dark = b.dark;
      dot.half_extent = std::max(b.box.width(), b.box.height()) / 2.0;
      p.quality = quality(b, d2);
    } else {
      p.quality = quality(b, 0.0);
    }
  }
  if (all_ok) {
    state_ = TrackerState::tracking;
  } else {
    state_ = TrackerState::lost;
    out.lost_this_frame = true;
  }
  out.state = state_;
}

double TargetTracker::quality(const Blob& b, double mahalanobis2) const {
  // Contrast relative to a good one, closeness to a filled ellipse, and
  // agreement with the prediction (3 sigma gives exp(-0.5) ~ 0.61).
  const double contrast = std::clamp((b.bright - b.dark) / cfg_.good_contrast, 0.0, 1.0);
  const double shape = std::clamp(1 - std::abs(b.fill_ratio - 1) / 0.5, 0.0, 1.0);
  const double consistency = std::exp(-0.5 * mahalanobis2 / 9);
  return contrast * shape * consistency;
}

void TargetTracker::fill_point(TrackedPoint& p, const Eigen::Vector2d& pixel) const {
  p.pixel = pixel;
  p.normalized = Eigen::Vector2d((pixel.x() - cfg_.camera.u0) / cfg_.camera.px,
                                 (pixel.y() - cfg_.camera.v0) / cfg_.camera.py);
}

void TargetTracker::finish(TrackerOutput& out) const {
  out.detections = detections_;
  out.cog_valid = std::all_of(out.points.begin(), out.points.end(), [](const TrackedPoint& p) { return p.valid; });
  out.cog_pixel.setZero();
  for (const TrackedPoint& p : out.points) out.cog_pixel += p.pixel / 4;
  out.cog_normalized = Eigen::Vector2d((out.cog_pixel.x() - cfg_.camera.u0) / cfg_.camera.px,
                                       (out.cog_pixel.y() - cfg_.camera.v0) / cfg_.camera.py);
}

}  // namespace hibre::tracker
