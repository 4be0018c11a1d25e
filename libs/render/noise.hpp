#pragma once
// Seeded Gaussian pixel noise, fast enough for every simulated frame.
//
// OpenCV's RNG::fill(NORMAL) costs ~4 ms per 640x480 frame, more than the
// whole rendering. Here each pixel draws 16 random bits (4 per 64-bit draw of
// splitmix64) that index a table of the rounded inverse normal CDF at the
// 65536 quantiles (i + 0.5) / 65536: exactly Gaussian up to the table's
// resolution, with tails cut at about 4.3 sigma.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hibre::render {

class GaussianNoise {
 public:
  // pixels[i] = saturate(pixels[i] + round(N(0, sigma^2))), the same for the
  // same seed. sigma > 0.
  void add(uint8_t* pixels, size_t count, double sigma, uint64_t seed);

 private:
  void build_table(double sigma);
  double table_sigma_ = -1;
  std::vector<int16_t> table_;  // 65536 rounded quantiles
};

}  // namespace hibre::render
