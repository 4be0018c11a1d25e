#pragma once
// An owning 8-bit gray image: row-major, no padding (stride == width), so that
// it maps onto cv::Mat and vpImage<unsigned char> without a copy (see
// image_views.hpp) and onto an LCM byte array with one memcpy.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hibre::render {

struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> data;  // height rows of width pixels

  Image8() = default;
  Image8(int w, int h, uint8_t fill = 0) { resize(w, h, fill); }

  // Keeps the allocation when the size does not change (the renderer calls it
  // every frame).
  void resize(int w, int h, uint8_t fill = 0) {
    if (w < 0 || h < 0) {
      throw std::invalid_argument("Image8::resize: negative size " + std::to_string(w) + "x" +
                                  std::to_string(h));
    }
    width = w;
    height = h;
    data.assign(static_cast<size_t>(w) * static_cast<size_t>(h), fill);
  }

  bool empty() const { return data.empty(); }
  uint8_t* row(int v) { return data.data() + static_cast<size_t>(v) * static_cast<size_t>(width); }
  const uint8_t* row(int v) const {
    return data.data() + static_cast<size_t>(v) * static_cast<size_t>(width);
  }
  // Pixel (column u, row v); no bounds check, as in cv::Mat::at.
  uint8_t& at(int u, int v) { return row(v)[u]; }
  uint8_t at(int u, int v) const { return row(v)[u]; }
};

}  // namespace hibre::render
