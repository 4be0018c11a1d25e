#include "tracker/detector.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace hibre::tracker {

namespace {

constexpr double kMaxSideRatio = 6.0;  // longest / shortest side: views up to ~75 degrees oblique
constexpr int kMaxPreCandidates = 256;
constexpr double kPlateGrayTolerance = 0.15;  // of the dot/plate contrast

}  // namespace

std::array<int, 4> order_corners(const std::array<Eigen::Vector2d, 4>& p) {
  const Eigen::Vector2d c = (p[0] + p[1] + p[2] + p[3]) / 4;
  std::array<int, 4> idx{0, 1, 2, 3};
  // atan2 with v down grows clockwise on screen: left, top, right, bottom.
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return std::atan2(p[a].y() - c.y(), p[a].x() - c.x()) < std::atan2(p[b].y() - c.y(), p[b].x() - c.x());
  });
  int first = 0;
  for (int k = 1; k < 4; ++k) {
    if (p[idx[k]].sum() < p[idx[first]].sum()) first = k;
  }
  std::rotate(idx.begin(), idx.begin() + first, idx.end());
  return idx;
}

bool is_convex_quad(const std::array<Eigen::Vector2d, 4>& p) {
  int sign = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = p[(k + 1) % 4] - p[k], b = p[(k + 2) % 4] - p[(k + 1) % 4];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (std::abs(cross) < 1e-9) return false;
    const int s = cross > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

TargetDetector::TargetDetector(const DetectorConfig& config) : cfg_(config) {}

std::optional<Detection> TargetDetector::detect(const GrayView& frame) {
  frame.validate("TargetDetector::detect");
  candidates_.clear();
  const cv::Mat img(frame.height, frame.width, CV_8UC1, const_cast<uint8_t*>(frame.data),
                    static_cast<size_t>(frame.stride));
  // Dark = below the threshold (OpenCV's BINARY_INV keeps src <= t).
  int threshold = cfg_.threshold;
  if (threshold == 0) {
    threshold = static_cast<int>(cv::threshold(img, mask_, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU)) + 1;
  } else {
    cv::threshold(img, mask_, threshold - 1, 255, cv::THRESH_BINARY_INV);
  }
  const int n = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);

  int pre = 0;
  for (int k = 1; k < n && pre < kMaxPreCandidates; ++k) {
    const int* s = stats_.ptr<int>(k);
    const int area = s[cv::CC_STAT_AREA];
    if (area < cfg_.min_dot_pixels || area > cfg_.max_dot_pixels) continue;
    const PixelRect box{s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_LEFT] + s[cv::CC_STAT_WIDTH] - 1,
                        s[cv::CC_STAT_TOP] + s[cv::CC_STAT_HEIGHT] - 1};
    if (box.u_min == 0 || box.v_min == 0 || box.u_max == frame.width - 1 || box.v_max == frame.height - 1) continue;
    ++pre;
    // Measure it alone in its box plus the ring.
    const int m = 4;
    const auto& blobs = finder_.find(frame, {box.u_min - m, box.v_min - m, box.u_max + m, box.v_max + m},
                                     threshold, cfg_.min_dot_pixels, 4);
    const auto it = std::find_if(blobs.begin(), blobs.end(), [&](const Blob& b) {
      return b.pixel_count == area && b.box.u_min == box.u_min && b.box.v_min == box.v_min;
    });
    if (it == blobs.end()) continue;
    const Blob& b = *it;  // the component itself, measured
    if (b.touches_window_border || b.touches_image_border) continue;
    if (b.enclosure < cfg_.min_enclosure || b.bright - b.dark < cfg_.min_contrast) continue;
    if (b.fill_ratio < cfg_.min_fill_ratio || b.fill_ratio > cfg_.max_fill_ratio) continue;
    candidates_.push_back(b);
  }
  if (candidates_.size() < 4) return std::nullopt;
  std::sort(candidates_.begin(), candidates_.end(), [](const Blob& a, const Blob& b) {
    return std::abs(a.fill_ratio - 1) < std::abs(b.fill_ratio - 1);
  });
  if (static_cast<int>(candidates_.size()) > cfg_.max_candidates) candidates_.resize(static_cast<size_t>(cfg_.max_candidates));

  std::optional<Detection> best;
  const int c = static_cast<int>(candidates_.size());
  for (int i0 = 0; i0 < c; ++i0)
    for (int i1 = i0 + 1; i1 < c; ++i1)
      for (int i2 = i1 + 1; i2 < c; ++i2)
        for (int i3 = i2 + 1; i3 < c; ++i3) {
          const std::array<const Blob*, 4> q{&candidates_[i0], &candidates_[i1], &candidates_[i2], &candidates_[i3]};
          int amin = q[0]->pixel_count, amax = amin;
          double rmax = 0, bmin = 255, bmax = 0, contrast = 0;
          for (const Blob* b : q) {
            amin = std::min(amin, b->pixel_count);
            amax = std::max(amax, b->pixel_count);
            rmax = std::max(rmax, b->radius());
            bmin = std::min(bmin, b->bright);
            bmax = std::max(bmax, b->bright);
            contrast += (b->bright - b->dark) / 4;
          }
          if (amax > cfg_.max_area_ratio * amin) continue;
          if (bmax - bmin > 0.25 * contrast) continue;  // one plate, one gray
          const std::array<Eigen::Vector2d, 4> pts{q[0]->centroid, q[1]->centroid, q[2]->centroid, q[3]->centroid};
          const std::array<int, 4> order = order_corners(pts);
          std::array<Eigen::Vector2d, 4> o;
          for (int k = 0; k < 4; ++k) o[k] = pts[order[k]];
          if (!is_convex_quad(o)) continue;
          double smin = 1e300, smax = 0;
          for (int k = 0; k < 4; ++k) {
            const double s = (o[(k + 1) % 4] - o[k]).norm();
            smin = std::min(smin, s);
            smax = std::max(smax, s);
          }
          if (smin < cfg_.min_spacing_in_diameters * 2 * rmax || smax > kMaxSideRatio * smin) continue;
          // One plate between the dots: the side midpoints and the centre have
          // the plate's gray (a wall between two plates is bright, not the same).
          const double plate = (bmin + bmax) / 2, tolerance = kPlateGrayTolerance * contrast;
          bool on_plate = true;
          for (int k = 0; k < 5 && on_plate; ++k) {
            const Eigen::Vector2d p = k < 4 ? Eigen::Vector2d((o[k] + o[(k + 1) % 4]) / 2)
                                            : Eigen::Vector2d((o[0] + o[1] + o[2] + o[3]) / 4);
            const int g = frame.at(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
            on_plate = std::abs(g - plate) <= tolerance;
          }
          if (!on_plate) continue;
          // Score: dissimilar sizes, non-elliptic blobs and uneven plate gray cost.
          double score = std::log(static_cast<double>(amax) / amin) + (bmax - bmin) / contrast;
          for (const Blob* b : q) score += std::abs(b->fill_ratio - 1);
          if (best && score >= best->score) continue;
          Detection d;
          for (int k = 0; k < 4; ++k) d.dots[k] = *q[order[k]];
          d.threshold = threshold;
          d.score = score;
          best = d;
        }
  return best;
}

}  // namespace hibre::tracker
