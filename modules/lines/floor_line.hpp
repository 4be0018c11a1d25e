#pragma once
// Floor lines and their images, for a camera at height h above the floor with
// a horizontal optical axis (hibre's camera: the pan turns it about the
// vertical only). The servo uses these for s* (the image of the wall line at
// the wanted distance and angle) and to read a tracked line back as a
// distance and an angle; the tracker uses the pixel <-> normalized
// conversion. Conventions: modules/lines/README.md.
#include <optional>

namespace hibre::lines {

// x cos(theta) + y sin(theta) = rho in normalized image coordinates.
struct ImageLine {
  double rho = 0;
  double theta = 0;
};

// A line on the floor, in the camera's horizontal frame (X right, Z forward):
// X cos(a) - Z sin(a) = d. a in (-pi/2, pi/2]: angle from the optical axis to
// the line, positive toward +X; d: signed distance from the camera's foot
// point, positive on the right.
struct FloorLine {
  double d = 0;
  double a = 0;
};

// The pair of (rho, theta) hibre publishes for a line: theta in (-pi, 0], the
// normal pointing up in the image (toward the horizon, the wall's side of a
// floor line). A vertical image line (sin theta = 0) gets theta = 0.
// Throws std::invalid_argument on non-finite values.
ImageLine canonical(ImageLine line);

// The image of a floor line; throws std::invalid_argument when h <= 0 or the
// values are not finite.
ImageLine image_of_floor_line(const FloorLine& floor, double camera_height);

// The floor line whose image is `line` (either (rho, theta) pair). Throws
// std::invalid_argument for the horizon (y = 0, no floor line), h <= 0 or
// non-finite values.
FloorLine floor_line_of_image(const ImageLine& line, double camera_height);

// Pixel coordinates (u, v) <-> normalized: u = px x + u0, v = py y + v0.
struct Intrinsics {
  double px = 600, py = 600, u0 = 320, v0 = 240;
};

// The line A u + B v + C = 0 in pixels as a canonical normalized line;
// nothing when (A, B) = (0, 0).
std::optional<ImageLine> normalized_line(double A, double B, double C, const Intrinsics& k);

// The floor point seen at pixel (u, v), in the camera's horizontal frame (X
// right, Z forward, metres): Z = h / y, X = x Z. Nothing at or above the
// horizon (y <= 0). The servo reads the wall's end (end_u, end_v) with it.
struct FloorPoint {
  double X = 0, Z = 0;
};
std::optional<FloorPoint> floor_point_of_pixel(double u, double v, const Intrinsics& k, double camera_height);

// A canonical normalized line as A u + B v + C = 0 in pixels, (A, B) unit.
struct PixelLine {
  double A = 0, B = 0, C = 0;
};
PixelLine pixel_line(const ImageLine& line, const Intrinsics& k);

}  // namespace hibre::lines
