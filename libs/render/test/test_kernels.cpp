// The renderer's vector kernels against the plain loops: the depth test of
// a span (the same buffers bit for bit, on random spans, planes and buffers:
// ties, NaN, both signs, spans of every length and alignment, nothing
// written outside the span) and the dots' sample counts.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "render/depth_span.hpp"
#include "render/dot_samples.hpp"

namespace hibre::render::detail {
namespace {

struct Row {
  std::vector<float> z;
  std::vector<uint8_t> g;
  std::vector<uint16_t> id;
  bool operator==(const Row& o) const {
    return std::memcmp(z.data(), o.z.data(), z.size() * sizeof(float)) == 0 && g == o.g && id == o.id;
  }
};

TEST(DepthSpan, EveryKernelWritesWhatThePlainLoopWrites) {
  constexpr int kWidth = 96;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> pos(0, kWidth - 1);
  int kernels = 0;
  for (const Kernel k : {Kernel::scalar, Kernel::sse2, Kernel::avx2}) {
    if (!has_kernel(k)) continue;
    ++kernels;
    for (int trial = 0; trial < 20000; ++trial) {
      Row start{std::vector<float>(kWidth), std::vector<uint8_t>(kWidth), std::vector<uint16_t>(kWidth)};
      const double A = unit(rng) * std::pow(10.0, unit(rng) * 4), row = unit(rng) * 3;
      for (int j = 0; j < kWidth; ++j) {
        const int kind = static_cast<int>(rng() % 8);
        // Ties with the surface's own 1/z, empty pixels, NaN, random depths.
        start.z[static_cast<size_t>(j)] =
            kind == 0   ? static_cast<float>(A * j + row)
            : kind == 1 ? 0.0f
            : kind == 2 ? std::numeric_limits<float>::quiet_NaN()
                        : static_cast<float>(unit(rng) * 3);
        start.g[static_cast<size_t>(j)] = static_cast<uint8_t>(rng());
        start.id[static_cast<size_t>(j)] = static_cast<uint16_t>(rng());
      }
      int j0 = pos(rng), j1 = pos(rng);
      if (trial % 5 == 0) j1 = j0 - 1;  // empty spans too
      else if (trial % 7 == 0) std::swap(j0, j1);  // reversed: empty as well, or not
      const uint8_t gray = static_cast<uint8_t>(rng());
      const uint16_t plate = static_cast<uint16_t>(rng());
      Row want = start, got = start;
      depth_span_scalar(want.z.data(), want.g.data(), want.id.data(), j0, j1, A, row, gray, plate);
      depth_span_with(k, got.z.data(), got.g.data(), got.id.data(), j0, j1, A, row, gray, plate);
      ASSERT_TRUE(want == got) << "kernel " << static_cast<int>(k) << ", span " << j0 << ".." << j1 << ", A "
                               << A << ", row " << row;
    }
  }
  EXPECT_GE(kernels, 1);
  // The one the renderer uses is one of them.
  Row a{std::vector<float>(16, 0.5f), std::vector<uint8_t>(16, 1), std::vector<uint16_t>(16, 2)}, b = a;
  depth_span(a.z.data(), a.g.data(), a.id.data(), 0, 15, 0.01, 0.45, 9, 3);
  depth_span_scalar(b.z.data(), b.g.data(), b.id.data(), 0, 15, 0.01, 0.45, 9, 3);
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.g[0], 1);   // 0.45 < 0.5: behind
  EXPECT_EQ(a.g[15], 9);  // 0.6 > 0.5: in front
}

// Samples on and near a dot's edge (counts that a rounding would change),
// behind the camera (hz <= 0), NaN, every count 1..64.
TEST(DotSamples, EveryKernelCountsWhatThePlainLoopCounts) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (const Kernel k : {Kernel::sse2, Kernel::avx2}) {
    if (!has_kernel(k)) continue;
    for (int trial = 0; trial < 20000; ++trial) {
      const int n = 1 + static_cast<int>(rng() % 64);
      const double cx = unit(rng) * 0.1, cy = unit(rng) * 0.1, r = 0.02 + 0.01 * unit(rng);
      std::vector<double> hx(static_cast<size_t>(n)), hy(hx), hz(hx);
      for (size_t s = 0; s < hx.size(); ++s) {
        const double angle = M_PI * unit(rng), rho = r * (1 + 1e-15 * unit(rng) * (trial % 3));
        hz[s] = rng() % 10 == 0 ? -unit(rng) * unit(rng) : 0.5 + std::abs(unit(rng));
        hx[s] = (cx + rho * std::cos(angle)) * hz[s];
        hy[s] = (cy + rho * std::sin(angle)) * hz[s];
        if (rng() % 50 == 0) hz[s] = std::numeric_limits<double>::quiet_NaN();
        if (rng() % 50 == 0) hz[s] = 0;
      }
      const int want = samples_inside_with(Kernel::scalar, hx.data(), hy.data(), hz.data(), n, cx, cy, r * r);
      ASSERT_EQ(samples_inside_with(k, hx.data(), hy.data(), hz.data(), n, cx, cy, r * r), want)
          << "kernel " << static_cast<int>(k) << ", trial " << trial;
    }
  }
  const double x[3] = {0, 0.5, 2}, y[3] = {0, 0, 0}, z[3] = {1, 1, 1};
  EXPECT_EQ(samples_inside(x, y, z, 3, 0, 0, 1), 2);  // 0 and 0.5 within 1 of the centre, not 2
}

}  // namespace
}  // namespace hibre::render::detail
