#include "tracker/blob_finder.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::tracker {

double Blob::radius() const { return std::sqrt(pixel_count / M_PI); }

namespace {

constexpr int kMargin = 2;  // pixels around a blob's box that the centroid and the ring use

PixelRect clip(PixelRect r, int width, int height) {
  r.u_min = std::max(r.u_min, 0);
  r.v_min = std::max(r.v_min, 0);
  r.u_max = std::min(r.u_max, width - 1);
  r.v_max = std::min(r.v_max, height - 1);
  return r;
}

}  // namespace

const std::vector<Blob>& BlobFinder::find(const GrayView& frame, PixelRect window, int threshold,
                                          int min_pixels, int max_blobs) {
  blobs_.clear();
  components_.clear();
  window = clip(window, frame.width, frame.height);
  if (window.empty()) return blobs_;
  const int w = window.width(), h = window.height();
  labels_.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = frame.row(window.v_min + y) + window.u_min;
    int32_t* lab = labels_.data() + static_cast<size_t>(y) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x) lab[x] = -(row[x] < threshold);
  }
  // Flood fill from each unvisited dark pixel, accumulating binary moments.
  int next_label = 1;
  for (int start = 0; start < w * h; ++start) {
    if (labels_[static_cast<size_t>(start)] != -1) continue;
    Component c{next_label++, 0, {w, h, -1, -1}, 0, 0, 0, 0, 0, 255};
    stack_.clear();
    stack_.push_back(start);
    labels_[static_cast<size_t>(start)] = c.label;
    while (!stack_.empty()) {
      const int p = stack_.back();
      stack_.pop_back();
      const int x = p % w, y = p / w;
      const double u = x + window.u_min, v = y + window.v_min;
      ++c.count;
      c.su += u, c.sv += v, c.suu += u * u, c.suv += u * v, c.svv += v * v;
      c.dark = std::min<int>(c.dark, frame.at(static_cast<int>(u), static_cast<int>(v)));
      c.box.u_min = std::min(c.box.u_min, x), c.box.u_max = std::max(c.box.u_max, x);
      c.box.v_min = std::min(c.box.v_min, y), c.box.v_max = std::max(c.box.v_max, y);
      for (int dy = -1; dy <= 1; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= w) continue;
          int32_t& l = labels_[static_cast<size_t>(yy * w + xx)];
          if (l == -1) {
            l = c.label;
            stack_.push_back(yy * w + xx);
          }
        }
      }
    }
    if (c.count >= min_pixels) components_.push_back(c);
  }
  std::sort(components_.begin(), components_.end(),
            [](const Component& a, const Component& b) { return a.count > b.count; });
  if (static_cast<int>(components_.size()) > max_blobs) components_.resize(static_cast<size_t>(max_blobs));
  blobs_.resize(components_.size());
  for (size_t i = 0; i < components_.size(); ++i) measure(frame, window, components_[i], threshold, blobs_[i]);
  return blobs_;
}

void BlobFinder::measure(const GrayView& frame, const PixelRect& window, const Component& c,
                         int threshold, Blob& b) const {
  const int w = window.width();
  b.pixel_count = c.count;
  b.dark = c.dark;
  b.box = {c.box.u_min + window.u_min, c.box.v_min + window.v_min, c.box.u_max + window.u_min,
           c.box.v_max + window.v_min};
  const PixelRect want{b.box.u_min - kMargin, b.box.v_min - kMargin, b.box.u_max + kMargin,
                       b.box.v_max + kMargin};
  const PixelRect m = clip(want, frame.width, frame.height);
  const PixelRect in = {std::max(m.u_min, window.u_min), std::max(m.v_min, window.v_min),
                        std::min(m.u_max, window.u_max), std::min(m.v_max, window.v_max)};
  auto differ = [](const PixelRect& a, const PixelRect& b2) {
    return a.u_min != b2.u_min || a.v_min != b2.v_min || a.u_max != b2.u_max || a.v_max != b2.v_max;
  };
  // Cut by the image's edge (the blob or its measuring margin): the dot is
  // partly out, or too near the edge to be measured whole. Cut by the window
  // only: it may be larger than the window shows.
  b.touches_image_border = differ(want, m);
  b.touches_window_border = differ(m, in);

  // Shape: count over the area of the ellipse with the same second moments
  // (4 pi sqrt(det C)); the 1/12 is the spread of a pixel itself.
  const double n = c.count, mu = c.su / n, mv = c.sv / n;
  const double cuu = c.suu / n - mu * mu + 1.0 / 12, cvv = c.svv / n - mv * mv + 1.0 / 12;
  const double cuv = c.suv / n - mu * mv;
  const double det = std::max(cuu * cvv - cuv * cuv, 1e-12);
  b.fill_ratio = n / (4 * M_PI * std::sqrt(det));

  // Ring: the border of the margin box. Its bright pixels give the plate level.
  double ring_sum = 0;
  int ring_bright = 0, ring_total = 0;
  auto ring_pixel = [&](int u, int v) {
    const uint8_t g = frame.at(u, v);
    ++ring_total;
    if (g >= threshold) {
      ++ring_bright;
      ring_sum += g;
    }
  };
  for (int u = in.u_min; u <= in.u_max; ++u) {
    ring_pixel(u, in.v_min);
    if (in.v_max != in.v_min) ring_pixel(u, in.v_max);
  }
  for (int v = in.v_min + 1; v < in.v_max; ++v) {
    ring_pixel(in.u_min, v);
    if (in.u_max != in.u_min) ring_pixel(in.u_max, v);
  }
  b.enclosure = ring_total > 0 ? static_cast<double>(ring_bright) / ring_total : 0;
  b.bright = ring_bright > 0 ? ring_sum / ring_bright : threshold;

  // Darkness-weighted centroid over the margin box, this blob and bright pixels only.
  double s = 0, su = 0, sv = 0;
  for (int v = in.v_min; v <= in.v_max; ++v) {
    const uint8_t* row = frame.row(v);
    const int32_t* lab = labels_.data() + static_cast<size_t>(v - window.v_min) * static_cast<size_t>(w);
    for (int u = in.u_min; u <= in.u_max; ++u) {
      const int32_t l = lab[u - window.u_min];
      if (l != 0 && l != c.label) continue;
      const double wgt = b.bright - row[u];
      s += wgt, su += wgt * u, sv += wgt * v;
    }
  }
  b.centroid = s > 0 ? Eigen::Vector2d(su / s, sv / s) : Eigen::Vector2d(mu, mv);
}

}  // namespace hibre::tracker
