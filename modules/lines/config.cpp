#include "lines/config.hpp"

#include <cmath>

namespace hibre::lines {

const char* to_string(Side s) { return s == Side::left ? "left" : "right"; }

std::optional<Side> parse_side(const std::string& s) {
  if (s == "left") return Side::left;
  if (s == "right") return Side::right;
  return std::nullopt;
}

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0; }
}  // namespace

std::string validate(const LineConfig& c) {
  if (!positive(c.camera.px) || !positive(c.camera.py)) return "camera px, py must be > 0";
  if (!non_negative(c.camera.u0) || !non_negative(c.camera.v0)) return "camera u0, v0 must be >= 0";
  const DetectorConfig& d = c.detector;
  if (!non_negative(d.blur_sigma) || d.blur_sigma > 10) return "detector.blur_sigma must be in [0, 10]";
  if (!positive(d.canny_low) || !(d.canny_high >= d.canny_low)) return "detector: need 0 < canny_low <= canny_high";
  if (d.hough_votes < 1 || !positive(d.hough_min_length) || !non_negative(d.hough_max_gap))
    return "detector: hough_votes >= 1, hough_min_length > 0, hough_max_gap >= 0";
  if (!(d.min_slope_deg >= 0 && d.min_slope_deg < 45)) return "detector.min_slope_deg must be in [0, 45)";
  if (!positive(d.floor_tolerance)) return "detector.floor_tolerance must be > 0";
  if (!(d.floor_share >= 0 && d.floor_share <= 1)) return "detector.floor_share must be in [0, 1]";
  const ProbeConfig& p = c.probe;
  if (p.min_contrast < 1 || p.min_contrast > 255) return "min_contrast must be in 1..255";
  if (!(p.offset_min >= 1 && p.offset_max >= p.offset_min && p.offset_max <= 20))
    return "probe: need 1 <= offset_min <= offset_max <= 20";
  if (!positive(p.min_run_px) || !non_negative(p.max_gap_px) || !non_negative(p.border_margin_px) ||
      !non_negative(p.horizon_margin_px))
    return "probe: min_run_px > 0, max_gap_px, border_margin_px, horizon_margin_px >= 0";
  const TrackConfig& t = c.track;
  if (t.me_range < 1 || t.me_range > 100 || !positive(t.me_threshold) || !(t.me_sample_step >= 1) ||
      t.me_mask_size < 3 || t.me_mask_size > 15)
    return "track: me_range 1..100, me_threshold > 0, me_sample_step >= 1, me_mask_size 3..15";
  if (t.min_sites < 2 || !positive(t.min_length_px) || !(t.reinit_ratio > 0 && t.reinit_ratio <= 1))
    return "track: min_sites >= 2, min_length_px > 0, reinit_ratio in (0, 1]";
  if (!non_negative(t.end_margin_px) || !non_negative(t.end_horizon_margin_px))
    return "track: end margins must be >= 0";
  return "";
}

}  // namespace hibre::lines
