#pragma once
// A read-only view of an 8-bit gray frame (row-major, `stride` bytes per row):
// what the trackers' cores (dots, lines) take, so that they run on an LCM
// message's bytes, a decoded PNG, a cv::Mat, a vpImage or
// hibre::render::Image8 without a copy.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace hibre::image_codec {

struct GrayView {
  const uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // bytes from one row to the next, >= width

  GrayView() = default;
  GrayView(const uint8_t* d, int w, int h, int s = -1) : data(d), width(w), height(h), stride(s < 0 ? w : s) {}

  const uint8_t* row(int v) const { return data + static_cast<long>(v) * stride; }
  uint8_t at(int u, int v) const { return row(v)[u]; }

  // Throws std::invalid_argument saying what is wrong with the frame.
  void validate(const char* where) const {
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(std::string(where) + ": frame " + what);
    };
    if (width <= 0 || height <= 0) {
      fail("is empty (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    }
    if (width > 16384 || height > 16384) fail("is too large");
    if (data == nullptr) fail("has no pixel data");
    if (stride < width) fail("stride " + std::to_string(stride) + " < width " + std::to_string(width));
  }
};

}  // namespace hibre::image_codec
