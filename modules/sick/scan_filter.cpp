#include "sick/scan_filter.hpp"

#include <cmath>
#include <stdexcept>

#include "safe_text/safe_text.hpp"

namespace hibre::sick {

using safe_text::number;

void validate(const FilterConfig& c) {
  auto fail = [](const std::string& field, const std::string& what) {
    throw std::invalid_argument("scan filter: '" + field + "' " + what);
  };
  if (!std::isfinite(c.range_min) || c.range_min < 0)
    fail("range_min", "must be finite and >= 0, got " + number(c.range_min));
  if (!std::isfinite(c.range_max) || c.range_max < 0)
    fail("range_max", "must be finite and >= 0 (0: the sweep's), got " + number(c.range_max));
  if (c.range_max > 0 && c.range_max <= c.range_min)
    fail("range_max", "must be above range_min = " + number(c.range_min) + ", got " + number(c.range_max));
  if (c.beams < 0 || c.beams > kMaxBeams)
    fail("beams", "must be in [0, " + number(kMaxBeams) + "] (0: any), got " + number(c.beams));
  if (!std::isfinite(c.fov) || c.fov < 0 || c.fov > 2 * M_PI)
    fail("fov", "must be in [0, 2 pi] (0: any), got " + number(c.fov));
}

ScanFilter::ScanFilter(const FilterConfig& config) : config_(config) { validate(config_); }

void ScanFilter::set_config(const FilterConfig& config) {
  validate(config);
  config_ = config;
}

std::optional<std::string> ScanFilter::check(float angle_min, float angle_increment, float range_max,
                                             int n, const std::vector<float>& ranges) const {
  if (n < 0 || static_cast<size_t>(n) != ranges.size())
    return "sweep size: n = " + number(n) + " but " + number(ranges.size()) + " ranges";
  if (config_.beams > 0 && n != config_.beams)
    return "sweep size: " + number(n) + " beams, expected " + number(config_.beams);
  if (n < 1 || n > kMaxBeams) return "sweep size: " + number(n) + " beams";
  if (!std::isfinite(angle_min) || !std::isfinite(angle_increment))
    return "sweep angles: angle_min " + number(angle_min) + ", angle_increment " + number(angle_increment) +
           " are not finite";
  if (!(angle_increment > 0)) return "sweep angles: angle_increment " + number(angle_increment) + " is not > 0";
  const double first = angle_min, span = static_cast<double>(n - 1) * angle_increment;
  if (first < -M_PI - kAngleTolerance || first + span > M_PI + kAngleTolerance)
    return "sweep angles: from " + number(first) + " to " + number(first + span) + " rad, beyond +-pi";
  if (config_.fov > 0 && std::abs(span - config_.fov) > kAngleTolerance)
    return "sweep angles: spans " + number(span) + " rad, expected fov " + number(config_.fov);
  if (!std::isfinite(range_max) || !(range_max > 0))
    return "sweep range_max " + number(range_max) + " is not finite and > 0";
  return std::nullopt;
}

std::optional<std::string> ScanFilter::filter(float angle_min, float angle_increment,
                                              float range_max, int n,
                                              const std::vector<float>& ranges, Scan& out) {
  ++counts_.sweeps;
  if (auto why = check(angle_min, angle_increment, range_max, n, ranges)) {
    ++counts_.refused;
    last_refusal_ = *why;
    return why;
  }
  const float max = config_.range_max > 0 ? std::min(range_max, static_cast<float>(config_.range_max))
                                          : range_max;
  const auto min = static_cast<float>(config_.range_min);
  out.angle_min = angle_min;
  out.angle_increment = angle_increment;
  out.range_max = max;
  out.ranges.resize(ranges.size());
  out.valid.resize(ranges.size());
  out.n_invalid = 0;
  for (size_t i = 0; i < ranges.size(); ++i) {
    const float r = ranges[i];
    bool ok = false;
    if (std::isnan(r))
      ++counts_.nan;
    else if (std::isinf(r))
      ++counts_.inf;
    else if (r <= 0)
      ++counts_.nonpositive;
    else if (r < min)
      ++counts_.too_short;
    else if (r > max)
      ++counts_.too_long;
    else
      ok = true;
    out.ranges[i] = ok ? r : 0.0f;
    out.valid[i] = ok ? 1 : 0;
    if (!ok) ++out.n_invalid;
  }
  counts_.readings += static_cast<int64_t>(ranges.size());
  return std::nullopt;
}

}  // namespace hibre::sick
