#include "lines/image_line.hpp"

#include <cmath>
#include <stdexcept>

namespace hibre::lines {

ImageLine canonical(ImageLine line) {
  if (!std::isfinite(line.rho) || !std::isfinite(line.theta))
    throw std::invalid_argument("canonical: values must be finite");
  line.theta = robot::wrap_angle(line.theta);
  const double s = std::sin(line.theta);
  // sin(theta) > 0 points down: take the other pair. The vertical case
  // (sin = 0) is settled on cos(theta) = +1.
  if (s > 0 || (s == 0 && std::cos(line.theta) < 0)) {
    line.rho = -line.rho;
    line.theta = robot::wrap_angle(line.theta + M_PI);
  }
  return line;
}

std::optional<ImageLine> normalized_line(double A, double B, double C, const Intrinsics& k) {
  // A (px x + u0) + B (py y + v0) + C = 0.
  const double a = A * k.px, b = B * k.py, c = A * k.u0 + B * k.v0 + C;
  const double n = std::hypot(a, b);
  if (!(n > 0) || !std::isfinite(n) || !std::isfinite(c)) return std::nullopt;
  return canonical({-c / n, std::atan2(b / n, a / n)});
}

PixelLine pixel_line(const ImageLine& line, const Intrinsics& k) {
  // cos(theta) (u - u0) / px + sin(theta) (v - v0) / py - rho = 0.
  const double a = std::cos(line.theta) / k.px, b = std::sin(line.theta) / k.py;
  const double c = -a * k.u0 - b * k.v0 - line.rho;
  const double n = std::hypot(a, b);
  return {a / n, b / n, c / n};
}

}  // namespace hibre::lines
