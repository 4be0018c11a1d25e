#pragma once
// The SICK driver's filter, a pure core: a raw sweep (hibre.hw_laser_t's
// fields) becomes a validated scan, or is refused as a whole.
//
// Readings. Each range is checked on its own; an invalid one stays in place
// (so that beam i keeps its angle angle_min + i * angle_increment), with
// range 0 and valid = 0. Invalid: NaN, +-inf, <= 0, below range_min, beyond
// range_max. A reading equal to range_max is valid: it is what the laser
// reports when nothing is in range (the simulator does the same).
//
// Sweeps. A sweep whose size or angles do not make sense is refused whole
// (it would put every reading at a wrong bearing): a size that is not the
// expected beam count or that differs from its own n, angles that are not
// finite, a non-positive increment, a sweep reaching beyond +-pi, a span
// (n - 1) * angle_increment that is not the expected field of view, or a
// range_max that is not finite and > 0.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hibre::sick {

struct FilterConfig {
  double range_min = 0.05;  // m; readings below are invalid (> 0 are accepted above it)
  double range_max = 0;     // m; 0: the sweep's own range_max; else the smaller of both
  int beams = 361;          // expected number of readings; 0: any from 1 to kMaxBeams
  double fov = 3.14159265358979323846;  // expected span of the sweep (rad); 0: any
};
inline constexpr int kMaxBeams = 32767;
// Tolerance on the span, for angles carried as float.
inline constexpr double kAngleTolerance = 1e-3;

// Throws std::invalid_argument naming the field: range_min finite and >= 0,
// range_max finite and >= 0 and (when > 0) above range_min, beams in
// [0, kMaxBeams], fov finite in [0, 2 pi].
void validate(const FilterConfig& c);

struct Scan {
  float angle_min = 0, angle_increment = 0, range_max = 0;
  std::vector<float> ranges;   // m; 0 where invalid
  std::vector<int8_t> valid;   // 1 valid, 0 invalid (scan_t's boolean array)
  int n_invalid = 0;
};

// What the filter has seen, since construction.
struct FilterCounts {
  int64_t sweeps = 0;    // offered
  int64_t refused = 0;   // refused whole
  int64_t readings = 0;  // in accepted sweeps
  int64_t nan = 0, inf = 0, nonpositive = 0, too_short = 0, too_long = 0;  // invalid, by cause
};

class ScanFilter {
 public:
  explicit ScanFilter(const FilterConfig& config);  // throws (validate)
  void set_config(const FilterConfig& config);       // throws (validate)
  const FilterConfig& config() const { return config_; }

  // Filters one sweep into `out` (reused, resized). Returns why it is refused
  // (then `out` is unchanged), or nothing. n: the sweep's own count.
  std::optional<std::string> filter(float angle_min, float angle_increment, float range_max, int n,
                                    const std::vector<float>& ranges, Scan& out);

  const FilterCounts& counts() const { return counts_; }
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  std::optional<std::string> check(float angle_min, float angle_increment, float range_max, int n,
                                   const std::vector<float>& ranges) const;
  FilterConfig config_;
  FilterCounts counts_;
  std::string last_refusal_;
};

}  // namespace hibre::sick
