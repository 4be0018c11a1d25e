// The frame codec against OpenCV's PNG codec (an independent libpng user),
// and against every kind of bad frame a reader may get.
#include "image_codec/image_codec.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ic = hibre::image_codec;

namespace {

// A frame like the simulator's: a flat background, a few dark dots, an
// anti-aliased rim, and a noisy band (the hardest case for the compressor).
std::vector<uint8_t> test_frame(int w, int h) {
  std::vector<uint8_t> px(static_cast<size_t>(w) * h, 200);
  uint32_t s = 12345;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto& p = px[static_cast<size_t>(y) * w + x];
      const int dx = x % 80 - 40, dy = y % 80 - 40, r2 = dx * dx + dy * dy;
      if (r2 < 100) p = 20;
      else if (r2 < 121) p = 110;
      if (y > h - 20) p = static_cast<uint8_t>((s = s * 1664525u + 1013904223u) >> 24);
    }
  return px;
}

TEST(ImageCodec, PngRoundTripIsLosslessAndSmall) {
  const auto px = test_frame(640, 480);
  const auto png = ic::encode_png(px.data(), 640, 480);
  ASSERT_FALSE(png.empty());
  EXPECT_LT(png.size(), px.size() / 4);
  std::vector<uint8_t> scratch;
  const ic::Gray g = ic::decode_gray(ic::kPng, png.data(), png.size(), 640, 480, scratch);
  ASSERT_EQ(g.problem, "");
  EXPECT_EQ(std::vector<uint8_t>(g.pixels, g.pixels + px.size()), px);
}

TEST(ImageCodec, OpenCvReadsWhatWeWriteAndWeReadWhatItWrites) {
  const auto px = test_frame(64, 48);
  const auto png = ic::encode_png(px.data(), 64, 48);
  const cv::Mat theirs = cv::imdecode(png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(theirs.type(), CV_8UC1);
  EXPECT_EQ(std::vector<uint8_t>(theirs.datastart, theirs.dataend), px);

  std::vector<uint8_t> cv_png;
  const cv::Mat mine(48, 64, CV_8UC1, const_cast<uint8_t*>(px.data()));
  ASSERT_TRUE(cv::imencode(".png", mine, cv_png, {cv::IMWRITE_PNG_COMPRESSION, 9}));
  std::vector<uint8_t> scratch;
  const ic::Gray g = ic::decode_gray(ic::kPng, cv_png.data(), cv_png.size(), 64, 48, scratch);
  ASSERT_EQ(g.problem, "");
  EXPECT_EQ(std::vector<uint8_t>(g.pixels, g.pixels + px.size()), px);
}

TEST(ImageCodec, Gray8IsTheRawBytesAndEmptyFormatIsGray8) {
  const auto px = test_frame(16, 8);
  std::vector<uint8_t> scratch;
  for (const char* format : {ic::kGray8, ""}) {
    const ic::Gray g = ic::decode_gray(format, px.data(), px.size(), 16, 8, scratch);
    EXPECT_EQ(g.problem, "");
    EXPECT_EQ(g.pixels, px.data()) << "the message's bytes, not a copy";
  }
  const ic::Gray short_frame = ic::decode_gray(ic::kGray8, px.data(), px.size() - 1, 16, 8, scratch);
  EXPECT_EQ(short_frame.pixels, nullptr);
  EXPECT_NE(short_frame.problem.find("carries 127 bytes"), std::string::npos);
}

TEST(ImageCodec, RefusesWhatItCannotRead) {
  const auto px = test_frame(32, 16);
  const auto png = ic::encode_png(px.data(), 32, 16);
  std::vector<uint8_t> back;
  const auto problem = [&](const char* format, const std::vector<uint8_t>& bytes, int w, int h) {
    const ic::Gray g = ic::decode_gray(format, bytes.data(), bytes.size(), w, h, back);
    EXPECT_EQ(g.pixels == nullptr, !g.problem.empty());
    return g.problem;
  };
  EXPECT_NE(problem("jpeg", px, 32, 16).find("unknown frame format 'jpeg'"),
            std::string::npos);
  EXPECT_FALSE(ic::known_format("jpeg"));
  EXPECT_TRUE(ic::known_format("png"));
  EXPECT_NE(problem(ic::kPng, px, 32, 16).find("not a PNG"),
            std::string::npos);
  EXPECT_NE(problem(ic::kPng, png, 16, 32).find("the PNG is 32x16"),
            std::string::npos);
  EXPECT_NE(problem(ic::kPng, png, 0, 16).find("not usable"),
            std::string::npos);
  // Colour is not gray, whatever its size.
  std::vector<uint8_t> colour;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(16, 32, CV_8UC3, cv::Scalar(1, 2, 3)), colour));
  EXPECT_NE(problem(ic::kPng, colour, 32, 16).find("not 8-bit gray"),
            std::string::npos);
}

TEST(ImageCodec, EveryCutAndEveryFlippedByteIsAnErrorOrTheFrameNeverACrash) {
  const auto px = test_frame(32, 16);
  const auto png = ic::encode_png(px.data(), 32, 16);
  std::vector<uint8_t> back;
  for (size_t n = 0; n < png.size(); ++n) {
    const ic::Gray g = ic::decode_gray(ic::kPng, png.data(), n, 32, 16, back);
    EXPECT_NE(g.problem, "") << "cut at " << n;
    EXPECT_EQ(g.pixels, nullptr);
  }
  for (size_t i = 0; i < png.size(); ++i) {
    auto bad = png;
    bad[i] ^= 0x5a;
    // A flip may hit a byte no check covers (the IEND chunk after the pixels);
    // what decodes is then a 32x16 frame in the scratch buffer.
    const ic::Gray g = ic::decode_gray(ic::kPng, bad.data(), bad.size(), 32, 16, back);
    if (g.problem.empty()) {
      EXPECT_EQ(g.pixels, back.data()) << "flip at " << i;
      EXPECT_EQ(back.size(), px.size()) << "flip at " << i;
    }
  }
}

// The decoder does not check zlib's Adler-32 of the pixels (it cost 40% of a
// frame's decoding): the CRC of the IDAT chunk is what refuses a damaged
// compressed byte, every one of them.
TEST(ImageCodec, EveryFlippedByteOfThePixelDataIsRefused) {
  const auto px = test_frame(64, 48);
  const auto png = ic::encode_png(px.data(), 64, 48);
  size_t at = 8, idat = 0, length = 0;  // after the signature: chunks of length, type, data, CRC
  while (at + 8 <= png.size()) {
    size_t n = 0;
    for (int k = 0; k < 4; ++k) n = n << 8 | png[at + k];  // big-endian
    if (std::string(png.begin() + at + 4, png.begin() + at + 8) == "IDAT") {
      idat = at + 8;
      length = n;
      break;
    }
    at += 12 + n;
  }
  ASSERT_GT(length, 0u);
  std::vector<uint8_t> back;
  for (size_t i = idat; i < idat + length + 4; ++i) {  // the data and its CRC
    auto bad = png;
    bad[i] ^= 0x01;
    const ic::Gray g = ic::decode_gray(ic::kPng, bad.data(), bad.size(), 64, 48, back);
    EXPECT_NE(g.problem, "") << "flip at " << i;
    EXPECT_EQ(g.pixels, nullptr);
  }
}

}  // namespace
