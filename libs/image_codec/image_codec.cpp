#include "image_codec/image_codec.hpp"

#include <png.h>

#include <cstring>

namespace hibre::image_codec {

bool known_format(const std::string& format) {
  return format.empty() || format == kGray8 || format == kPng;
}

namespace {

void append(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
void no_flush(png_structp) {}

// libpng reports errors by longjmp from its error callback; the message is
// kept for the caller (libpng's default would print it on stderr).
struct ErrorSink {
  std::string message;
};
void on_error(png_structp png, png_const_charp msg) {
  static_cast<ErrorSink*>(png_get_error_ptr(png))->message = msg;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Reads from a byte range; running past its end is an error, not a read
// beyond the message.
struct Source {
  const uint8_t* data;
  size_t size;
  size_t at = 0;
};
void read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* src = static_cast<Source*>(png_get_io_ptr(png));
  if (n > src->size - src->at) png_error(png, "the PNG is cut short");
  std::memcpy(out, src->data + src->at, n);
  src->at += n;
}

// libpng's calls that may longjmp, each in a frame of its own that holds no
// object with a destructor (a longjmp would skip it).
bool read_header(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  return true;
}
bool read_rows(png_structp png, uint8_t* pixels, int width, int height) {
  if (setjmp(png_jmpbuf(png))) return false;
  for (int y = 0; y < height; ++y)
    png_read_row(png, pixels + static_cast<size_t>(y) * static_cast<size_t>(width), nullptr);
  // To its IEND: a file cut after the pixels is cut all the same (a log
  // damaged there), not silently accepted.
  png_read_end(png, nullptr);
  return true;
}

std::string decode_png(const uint8_t* data, size_t size, int width, int height,
                       std::vector<uint8_t>& pixels) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) return "the data is not a PNG file";
  ErrorSink sink;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  if (png == nullptr) return "cannot start the PNG decoder";
  png_infop info = png_create_info_struct(png);
  Source src{data, size};
  png_set_read_fn(png, &src, read_bytes);
  png_set_user_limits(png, kMaxSide, kMaxSide);
  // zlib's Adler-32 over the decoded pixels was 40% of a frame's decoding
  // (0.21 -> 0.10 ms on fig14's frames). Damage is still refused: the CRC of
  // every IDAT chunk covers every compressed byte (libpng errors on a
  // mismatch in a critical chunk), and the pixels are sized by the message.
  png_set_option(png, PNG_IGNORE_ADLER32, PNG_OPTION_ON);
  std::string wrong;
  if (info == nullptr || !read_header(png, info)) {
    wrong = "a damaged PNG header";
  } else {
    const auto w = static_cast<int>(png_get_image_width(png, info));
    const auto h = static_cast<int>(png_get_image_height(png, info));
    if (w != width || h != height)
      wrong = "the PNG is " + std::to_string(w) + "x" + std::to_string(h) + ", the frame says " +
              std::to_string(width) + "x" + std::to_string(height);
    else if (png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY || png_get_bit_depth(png, info) != 8)
      wrong = "the PNG is not 8-bit gray";
    else if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE)
      wrong = "the PNG is interlaced";
  }
  if (wrong.empty()) {
    // Sized by the message's dimensions, which the header matched: a header
    // that lies cannot make this allocate more.
    pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
    if (!read_rows(png, pixels.data(), width, height)) wrong = "a damaged PNG";
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!wrong.empty() && !sink.message.empty()) wrong += ": " + sink.message;
  return wrong;
}

bool write_all(png_structp png, png_infop info, const uint8_t* gray, int width, int height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, gray + static_cast<size_t>(y) * static_cast<size_t>(width));
  png_write_end(png, info);
  return true;
}

}  // namespace

std::vector<uint8_t> encode_png(const uint8_t* gray, int width, int height) {
  std::vector<uint8_t> out;
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) return out;
  out.reserve(static_cast<size_t>(width) * static_cast<size_t>(height) / 16 + 1024);
  ErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  png_set_write_fn(png, &out, append, no_flush);
  // Writing valid dimensions to memory fails only when memory runs out.
  const bool ok = info != nullptr && write_all(png, info, gray, width, height);
  png_destroy_write_struct(&png, &info);
  if (!ok) out.clear();
  return out;
}

Gray decode_gray(const std::string& format, const uint8_t* data, size_t size, int width,
                 int height, std::vector<uint8_t>& scratch) {
  Gray out;
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    out.problem = "frame dimensions " + std::to_string(width) + "x" + std::to_string(height) +
                  " are not usable";
    return out;
  }
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  if (format.empty() || format == kGray8) {
    if (size == n)
      out.pixels = data;
    else
      out.problem = "a gray8 frame " + std::to_string(width) + "x" + std::to_string(height) +
                    " carries " + std::to_string(size) + " bytes, not width * height = " +
                    std::to_string(n);
  } else if (format == kPng) {
    out.problem = decode_png(data, size, width, height, scratch);
    if (out.problem.empty()) out.pixels = scratch.data();
  } else {
    out.problem = "unknown frame format '" + format + "' (known: gray8, png)";
  }
  return out;
}

}  // namespace hibre::image_codec
