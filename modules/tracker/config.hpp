#pragma once
// Parameters of the 4-dot target tracker, with validation.
namespace hibre::tracker {

// Pinhole intrinsics (ViSP's vpCameraParameters without distortion) used to
// give points in normalized coordinates x = (u - u0) / px, y = (v - v0) / py.
struct CameraIntrinsics {
  double px = 600, py = 600, u0 = 320, v0 = 240;
};

// Full-frame detection: dark dots inside a bright plate.
struct DetectorConfig {
  int threshold = 128;          // gray level between dots and plate; 0 = Otsu on each frame
  int min_dot_pixels = 6;       // a dot covers at least this many pixels darker than the threshold
  int max_dot_pixels = 40000;
  double min_contrast = 40;     // plate gray - dot gray, gray levels
  double max_area_ratio = 4.0;  // largest / smallest dot of one target (perspective)
  double min_enclosure = 0.9;   // fraction of the ring around a dot that must be bright
  double min_fill_ratio = 0.7;  // a dot's pixel count over the area of its moment ellipse
  double max_fill_ratio = 1.3;
  double min_spacing_in_diameters = 1.5;  // nearest neighbour >= this many dot diameters away
  int max_candidates = 16;      // dots considered for the 4-combinations (best fill ratio first)
};

struct TrackerConfig {
  CameraIntrinsics camera;
  DetectorConfig detector;
  // Constant-velocity Kalman filter per dot, in pixels.
  double acceleration_psd = 1e5;         // white-acceleration spectral density, px^2/s^3
  double measurement_sigma = 0.3;        // px, a centroid's noise
  double initial_velocity_sigma = 300;   // px/s, right after a detection
  // Search window: half-size = dot half-extent + window_sigmas * predicted
  // position sigma + window_margin, clamped to [.., max_window_half].
  double window_sigmas = 4;
  int window_margin = 4;
  int max_window_half = 160;
  // Loss: a dot whose pixel count changes by more than this factor between
  // frames, or whose fill ratio leaves [min, max], is lost.
  double max_area_change = 2.0;
  double min_fill_ratio = 0.6;
  double max_fill_ratio = 1.45;
  double min_enclosure = 0.6;            // while tracking (a dot may near the plate's edge)
  double good_contrast = 100;            // contrast at which the quality's contrast term is 1
};

// Throws std::invalid_argument naming the field and its value.
void validate(const TrackerConfig& config);

}  // namespace hibre::tracker
