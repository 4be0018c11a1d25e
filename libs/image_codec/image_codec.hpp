#pragma once
// One decoder for every reader of camera frames (image_t's `format`), and the
// encoder of the compressed form. A frame travels and is logged either as
// raw 8-bit gray ("gray8": width * height bytes, row-major) or as a PNG file
// ("png": lossless, a few kB for the simulator's frames instead of 300 kB),
// as ROS's CompressedImage carries its format beside its bytes. Plain bytes
// in and out: no LCM, so that the tracker, the line tracker, the recorder
// and the tests share it whatever message the bytes came in.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hibre::image_codec {

inline constexpr const char* kGray8 = "gray8";
inline constexpr const char* kPng = "png";
// The largest side a frame may have (the tracker's limit too): bounds what a
// decoder allocates for a header that lies.
inline constexpr int kMaxSide = 16384;

// Whether `format` is one the decoder knows ("" is read as gray8: the
// format of every frame before the field existed).
bool known_format(const std::string& format);

// PNG of an 8-bit gray frame, lossless. Tuned for speed over size (no row
// filter, zlib level 1): the simulator's frames are flat backgrounds and
// dots, where filters gain little and cost most of the time.
std::vector<uint8_t> encode_png(const uint8_t* gray, int width, int height);

// A decoded frame: width * height gray bytes, row-major, at `pixels` (the
// message's own bytes for gray8, which are not copied; the caller's scratch
// buffer for png), or nullptr and what is wrong in `problem`.
struct Gray {
  const uint8_t* pixels = nullptr;
  std::string problem;
};

// Decodes a frame of any known format. Refuses, with a message: an unknown
// format, dimensions that are not usable or not the data's, a PNG cut short
// or damaged, colour or 16-bit. Never throws on bad bytes, and never
// allocates more than width * height for them. `scratch` is reused from
// frame to frame by a reader that keeps it.
Gray decode_gray(const std::string& format, const uint8_t* data, size_t size, int width,
                 int height, std::vector<uint8_t>& scratch);

}  // namespace hibre::image_codec
