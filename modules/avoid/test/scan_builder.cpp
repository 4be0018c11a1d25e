#include "scan_builder.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::avoid::test {

ScanBuilder::ScanBuilder(int beams, double max)
    : ranges(static_cast<size_t>(beams), static_cast<float>(max)),
      valid(static_cast<size_t>(beams), 1),
      angle_min(-M_PI / 2),
      angle_increment(M_PI / (beams - 1)),
      range_max(max) {}

ScanBuilder& ScanBuilder::point(double x, double y) {
  const int i = static_cast<int>(std::lround((std::atan2(y, x) - angle_min) / angle_increment));
  if (i < 0 || i >= static_cast<int>(ranges.size())) return *this;
  ranges[static_cast<size_t>(i)] = std::min(ranges[static_cast<size_t>(i)], static_cast<float>(std::hypot(x, y)));
  return *this;
}

ScanBuilder& ScanBuilder::wall_across(double x0) {
  for (size_t i = 0; i < ranges.size(); ++i) {
    const double a = angle_min + static_cast<double>(i) * angle_increment, c = std::cos(a);
    if (c * x0 > 1e-9) ranges[i] = std::min(ranges[i], static_cast<float>(std::min(range_max, x0 / c)));
  }
  return *this;
}

ScanBuilder& ScanBuilder::wall_along(double y0) {
  for (size_t i = 0; i < ranges.size(); ++i) {
    const double a = angle_min + static_cast<double>(i) * angle_increment, s = std::sin(a);
    if (s * y0 > 1e-9) ranges[i] = std::min(ranges[i], static_cast<float>(std::min(range_max, y0 / s)));
  }
  return *this;
}

ScanView ScanBuilder::view() const {
  return {ranges.data(), valid.data(), static_cast<int>(ranges.size()), angle_min, angle_increment, range_max};
}

}  // namespace hibre::avoid::test
