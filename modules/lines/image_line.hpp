#pragma once
// The tracker's lines in the image: the canonical (rho, theta) it publishes
// and the conversion between pixel and normalized lines. A line's ties to the
// floor (its image from a floor line and back, the floor point behind a
// pixel) are the robot's: robot/floor_view.hpp. Conventions:
// modules/lines/README.md.
#include <optional>

#include "robot/floor_view.hpp"

namespace hibre::lines {

// x cos(theta) + y sin(theta) = rho in normalized image coordinates.
using robot::ImageLine;

// The pair of (rho, theta) hibre publishes for a line: theta in (-pi, 0], the
// normal pointing up in the image (toward the horizon, the wall's side of a
// floor line). A vertical image line (sin theta = 0) gets theta = 0.
// Throws std::invalid_argument on non-finite values.
ImageLine canonical(ImageLine line);

// Pixel coordinates (u, v) <-> normalized: u = px x + u0, v = py y + v0.
struct Intrinsics {
  double px = 600, py = 600, u0 = 320, v0 = 240;
};

// The line A u + B v + C = 0 in pixels as a canonical normalized line;
// nothing when (A, B) = (0, 0).
std::optional<ImageLine> normalized_line(double A, double B, double C, const Intrinsics& k);

// A canonical normalized line as A u + B v + C = 0 in pixels, (A, B) unit.
struct PixelLine {
  double A = 0, B = 0, C = 0;
};
PixelLine pixel_line(const ImageLine& line, const Intrinsics& k);

}  // namespace hibre::lines
