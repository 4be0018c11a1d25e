#include "render/noise.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::render {

namespace {

// Inverse of the standard normal CDF by Newton's method on erfc, which the
// standard library provides to full double precision.
double inverse_normal_cdf(double p) {
  double x = 0;
  for (int i = 0; i < 60; ++i) {
    const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
    const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI);
    const double step = (cdf - p) / pdf;
    x -= std::clamp(step, -1.0, 1.0);
    if (std::abs(step) < 1e-12) break;
  }
  return x;
}

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

void GaussianNoise::build_table(double sigma) {
  table_.resize(65536);
  for (int i = 0; i < 32768; ++i) {  // symmetric: compute one half
    const double z = inverse_normal_cdf((i + 0.5) / 65536.0);
    const double n = std::clamp(std::round(sigma * z), -32767.0, 32767.0);
    table_[static_cast<size_t>(i)] = static_cast<int16_t>(n);
    table_[static_cast<size_t>(65535 - i)] = static_cast<int16_t>(-n);
  }
  table_sigma_ = sigma;
}

void GaussianNoise::add(uint8_t* pixels, size_t count, double sigma, uint64_t seed) {
  if (sigma != table_sigma_) build_table(sigma);
  uint64_t state = seed;
  const int16_t* t = table_.data();
  size_t i = 0;
  auto apply = [&](size_t k, uint64_t bits) {
    const int v = pixels[k] + t[bits & 0xffff];
    pixels[k] = static_cast<uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
  };
  for (; i + 4 <= count; i += 4) {
    const uint64_t r = splitmix64(state);
    apply(i, r);
    apply(i + 1, r >> 16);
    apply(i + 2, r >> 32);
    apply(i + 3, r >> 48);
  }
  if (i < count) {
    uint64_t r = splitmix64(state);
    for (; i < count; ++i, r >>= 16) apply(i, r);
  }
}

}  // namespace hibre::render
