#include "lines/floor_line.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hibre::lines {

namespace {

void require_finite(std::initializer_list<double> values, const char* where) {
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument(std::string(where) + ": values must be finite");
}

void require_height(double h, const char* where) {
  if (!std::isfinite(h) || h <= 0)
    throw std::invalid_argument(std::string(where) + ": camera height must be > 0, got " + std::to_string(h));
}

// Keeps angles in (-pi, pi].
double wrap(double a) {
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace

ImageLine canonical(ImageLine line) {
  require_finite({line.rho, line.theta}, "canonical");
  line.theta = wrap(line.theta);
  const double s = std::sin(line.theta);
  // sin(theta) > 0 points down: take the other pair. The vertical case
  // (sin = 0) is settled on cos(theta) = +1.
  if (s > 0 || (s == 0 && std::cos(line.theta) < 0)) {
    line.rho = -line.rho;
    line.theta = wrap(line.theta + M_PI);
  }
  return line;
}

ImageLine image_of_floor_line(const FloorLine& floor, double h) {
  require_height(h, "image_of_floor_line");
  require_finite({floor.d, floor.a}, "image_of_floor_line");
  // A floor point (X, h, Z) images at x = X / Z, y = h / Z; substituting in
  // X cos(a) - Z sin(a) = d gives x h cos(a) - y d = h sin(a).
  const double A = h * std::cos(floor.a), B = -floor.d, R = h * std::sin(floor.a);
  const double k = std::hypot(A, B);  // 0 only for d = 0 and a = +-pi/2 (cos(pi/2) is 6e-17)
  if (k < 1e-12 * h)
    throw std::invalid_argument("image_of_floor_line: a line through the camera's foot across the optical axis "
                                "(d = 0, a = +-pi/2) images to the horizon's point only");
  return canonical({R / k, std::atan2(B / k, A / k)});
}

FloorLine floor_line_of_image(const ImageLine& line, double h) {
  require_height(h, "floor_line_of_image");
  const ImageLine l = canonical(line);
  const double c = std::cos(l.theta), s = std::sin(l.theta);
  // (c, s, rho) = lambda (h cos a, -d, h sin a); cos(a) >= 0 fixes the sign
  // of lambda: that of c, or of rho when c = 0 (a = pi/2).
  const double n = std::hypot(c, l.rho);
  if (n < 1e-12)
    throw std::invalid_argument("floor_line_of_image: the horizon (rho = 0, theta = -pi/2) is no floor line");
  // |c| below 1e-12 is a = +-pi/2 up to rounding (cos(pi/2) is 6e-17): a = pi/2.
  const bool across = std::abs(c) < 1e-12 * n;
  const double sign = (across ? l.rho > 0 : c > 0) ? 1.0 : -1.0;
  const double lambda_h = sign * n;  // lambda * h
  FloorLine f;
  f.a = across ? M_PI / 2 : std::atan2(sign * l.rho, sign * c);
  f.d = -s * h / lambda_h;
  return f;
}

std::optional<ImageLine> normalized_line(double A, double B, double C, const Intrinsics& k) {
  // A (px x + u0) + B (py y + v0) + C = 0.
  const double a = A * k.px, b = B * k.py, c = A * k.u0 + B * k.v0 + C;
  const double n = std::hypot(a, b);
  if (!(n > 0) || !std::isfinite(n) || !std::isfinite(c)) return std::nullopt;
  return canonical({-c / n, std::atan2(b / n, a / n)});
}

std::optional<FloorPoint> floor_point_of_pixel(double u, double v, const Intrinsics& k, double h) {
  require_height(h, "floor_point_of_pixel");
  require_finite({u, v}, "floor_point_of_pixel");
  const double x = (u - k.u0) / k.px, y = (v - k.v0) / k.py;
  if (!(y > 0)) return std::nullopt;
  return FloorPoint{x * h / y, h / y};
}

PixelLine pixel_line(const ImageLine& line, const Intrinsics& k) {
  // cos(theta) (u - u0) / px + sin(theta) (v - v0) / py - rho = 0.
  const double a = std::cos(line.theta) / k.px, b = std::sin(line.theta) / k.py;
  const double c = -a * k.u0 - b * k.v0 - line.rho;
  const double n = std::hypot(a, b);
  return {a / n, b / n, c / n};
}

}  // namespace hibre::lines
