#pragma once
// Full-frame detection of the 4-dot target, no clicks: dark blobs enclosed by
// a bright plate (OpenCV connected components on the thresholded frame, then
// each candidate measured by BlobFinder), grouped into the 4 of similar size
// that form a plausible convex quadrilateral on one bright surface.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "tracker/blob_finder.hpp"
#include "tracker/config.hpp"
#include "image_codec/gray_view.hpp"

namespace hibre::tracker {

using image_codec::GrayView;  // the frames the core reads (libs/image_codec)

struct Detection {
  std::array<Blob, 4> dots;  // top-left, top-right, bottom-right, bottom-left in the image
  int threshold = 0;         // gray level used (the configured one, or Otsu's)
  double score = 0;          // lower is better (see detector.cpp)
};

class TargetDetector {
 public:
  explicit TargetDetector(const DetectorConfig& config);
  std::optional<Detection> detect(const GrayView& frame);
  // Blobs that passed the per-dot tests in the last call (diagnostics, tests).
  const std::vector<Blob>& last_candidates() const { return candidates_; }

 private:
  DetectorConfig cfg_;
  BlobFinder finder_;
  cv::Mat mask_, labels_, stats_, centroids_;
  std::vector<Blob> candidates_;
};

// Permutation that orders 4 points top-left, top-right, bottom-right,
// bottom-left: by angle around their mean (clockwise on screen), starting
// from the point with the smallest u + v.
std::array<int, 4> order_corners(const std::array<Eigen::Vector2d, 4>& points);

// True when the 4 points, in this order, form a strictly convex quadrilateral.
bool is_convex_quad(const std::array<Eigen::Vector2d, 4>& points);

}  // namespace hibre::tracker
