#pragma once
// Dark blobs in a window of a gray frame: 8-connected components of the
// pixels darker than a threshold, each measured with a sub-pixel centroid.
//
// The centroid weights every pixel of the blob's box (plus a 2-pixel margin)
// by its darkness relative to the surrounding plate, bright - I, so partly
// covered edge pixels count for their coverage: the result is the centroid of
// the dot's area, not of its thresholded pixels (which is quantised to the
// pixel grid). Pixels of other dark blobs are left out.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "image_codec/gray_view.hpp"
#include "tracker/output.hpp"

namespace hibre::tracker {

using image_codec::GrayView;  // the frames the core reads (libs/image_codec)

struct Blob {
  Eigen::Vector2d centroid{0, 0};  // darkness-weighted, pixels
  int pixel_count = 0;             // pixels darker than the threshold
  PixelRect box;                   // of those pixels
  double fill_ratio = 0;           // pixel_count / area of the moment ellipse: ~1 for a filled ellipse
  double bright = 0;               // mean gray of the bright part of the ring around the box
  double dark = 0;                 // darkest gray in the blob
  double enclosure = 0;            // fraction of that ring that is bright (not darker than threshold)
  bool touches_image_border = false;   // the blob, or its measuring margin, reaches the image's edge
  bool touches_window_border = false;  // ... reaches the window's edge (inside the image)
  double radius() const;           // equivalent radius sqrt(pixel_count / pi)
};

class BlobFinder {
 public:
  // Blobs with at least min_pixels pixels in `window` (clipped to the frame),
  // largest first, at most max_blobs of them measured (noise can make many).
  // The reference stays valid until the next call.
  const std::vector<Blob>& find(const GrayView& frame, PixelRect window, int threshold,
                                int min_pixels, int max_blobs = 32);

 private:
  struct Component {
    int label, count;
    PixelRect box;
    double su, sv, suu, suv, svv;
    int dark;
  };
  void measure(const GrayView& frame, const PixelRect& window, const Component& c, int threshold,
               Blob& out) const;

  std::vector<int32_t> labels_;  // window-sized: 0 = bright, -1 = dark unvisited, k > 0 = component k
  std::vector<int32_t> stack_;
  std::vector<Component> components_;
  std::vector<Blob> blobs_;
};

}  // namespace hibre::tracker
