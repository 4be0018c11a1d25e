#include "tracker/config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hibre::tracker {

namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream s;
  s << "tracker config: " << field << " = " << value << ": " << rule;
  throw std::invalid_argument(s.str());
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

void validate(const TrackerConfig& c) {
  require(positive(c.camera.px), "camera.px", c.camera.px, "must be finite and > 0");
  require(positive(c.camera.py), "camera.py", c.camera.py, "must be finite and > 0");
  require(std::isfinite(c.camera.u0), "camera.u0", c.camera.u0, "must be finite");
  require(std::isfinite(c.camera.v0), "camera.v0", c.camera.v0, "must be finite");
  const DetectorConfig& d = c.detector;
  require(d.threshold >= 0 && d.threshold <= 255, "detector.threshold", d.threshold, "must be in 0..255 (0 = Otsu)");
  require(d.min_dot_pixels >= 1, "detector.min_dot_pixels", d.min_dot_pixels, "must be >= 1");
  require(d.max_dot_pixels >= d.min_dot_pixels, "detector.max_dot_pixels", d.max_dot_pixels, "must be >= min_dot_pixels");
  require(positive(d.min_contrast), "detector.min_contrast", d.min_contrast, "must be > 0");
  require(std::isfinite(d.max_area_ratio) && d.max_area_ratio >= 1, "detector.max_area_ratio", d.max_area_ratio, "must be >= 1");
  require(d.min_enclosure >= 0 && d.min_enclosure <= 1, "detector.min_enclosure", d.min_enclosure, "must be in [0, 1]");
  require(positive(d.min_fill_ratio) && d.max_fill_ratio > d.min_fill_ratio, "detector.fill_ratio range", d.min_fill_ratio, "needs 0 < min < max");
  require(std::isfinite(d.min_spacing_in_diameters) && d.min_spacing_in_diameters >= 0, "detector.min_spacing_in_diameters", d.min_spacing_in_diameters, "must be >= 0");
  require(d.max_candidates >= 4 && d.max_candidates <= 64, "detector.max_candidates", d.max_candidates, "must be in 4..64");
  require(positive(c.acceleration_psd), "acceleration_psd", c.acceleration_psd, "must be > 0");
  require(positive(c.measurement_sigma), "measurement_sigma", c.measurement_sigma, "must be > 0");
  require(positive(c.initial_velocity_sigma), "initial_velocity_sigma", c.initial_velocity_sigma, "must be > 0");
  require(positive(c.window_sigmas), "window_sigmas", c.window_sigmas, "must be > 0");
  require(c.window_margin >= 2, "window_margin", c.window_margin, "must be >= 2");
  require(c.max_window_half >= 8, "max_window_half", c.max_window_half, "must be >= 8");
  require(std::isfinite(c.max_area_change) && c.max_area_change > 1, "max_area_change", c.max_area_change, "must be > 1");
  require(positive(c.min_fill_ratio) && c.max_fill_ratio > c.min_fill_ratio, "fill_ratio range", c.min_fill_ratio, "needs 0 < min < max");
  require(c.min_enclosure >= 0 && c.min_enclosure <= 1, "min_enclosure", c.min_enclosure, "must be in [0, 1]");
  require(positive(c.good_contrast), "good_contrast", c.good_contrast, "must be > 0");
}

}  // namespace hibre::tracker
