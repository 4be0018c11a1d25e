// The tracker's image lines against ViSP: pixel lines against
// vpMeterPixelConversion (lines and points), and the canonical pair.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include "lines/image_line.hpp"

namespace hibre::lines {
namespace {

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

// Normalized lines of every slope, through and away from the principal point.
const ImageLine kLines[] = {{0.0, -M_PI / 2}, {0.3, -1.2}, {-0.4, -0.3}, {0.05, 0.0},
                            {-0.2, -2.8},     {0.6, -1.9}, {0.1, -M_PI + 0.01}};

TEST(ImageLine, PixelLinesMatchVisp) {
  const vpCameraParameters cam(600, 610, 320, 240);
  const Intrinsics k{600, 610, 320, 240};
  for (const ImageLine& l : kLines) {
    double rho_p = 0, theta_p = 0;
    vpMeterPixelConversion::convertLine(cam, l.rho, l.theta, rho_p, theta_p);
    // ViSP: u cos(theta_p) + v sin(theta_p) = rho_p; ours A u + B v + C = 0, (A, B) unit.
    const PixelLine p = pixel_line(l, k);
    const double sign = p.A * std::cos(theta_p) + p.B * std::sin(theta_p) > 0 ? 1 : -1;
    EXPECT_NEAR(p.A, sign * std::cos(theta_p), 1e-9);
    EXPECT_NEAR(p.B, sign * std::sin(theta_p), 1e-9);
    EXPECT_NEAR(p.C, -sign * rho_p, 1e-9);
    // And back to the normalized line, canonical.
    const auto back = normalized_line(p.A, p.B, p.C, k);
    ASSERT_TRUE(back.has_value());
    const ImageLine c = canonical(l);
    EXPECT_NEAR(back->rho, c.rho, 1e-9);
    EXPECT_NEAR(angle_diff(back->theta, c.theta), 0, 1e-9);
  }
}

TEST(ImageLine, PointsOfTheLineLieOnItsPixelLine) {
  const vpCameraParameters cam(600, 610, 320, 240);
  const Intrinsics k{600, 610, 320, 240};
  for (const ImageLine& l : kLines) {
    const PixelLine pl = pixel_line(l, k);
    for (double s : {-0.5, 0.0, 0.2, 0.7}) {
      // The foot of the normal plus s along the line, in normalized coordinates.
      const double x = l.rho * std::cos(l.theta) - s * std::sin(l.theta);
      const double y = l.rho * std::sin(l.theta) + s * std::cos(l.theta);
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(cam, x, y, u, v);
      EXPECT_NEAR(pl.A * u + pl.B * v + pl.C, 0, 1e-9) << "rho " << l.rho << " theta " << l.theta;
    }
  }
}

TEST(ImageLine, CanonicalKeepsTheLine) {
  const ImageLine l = canonical({0.2, 2.0});  // normal pointing down: flipped
  EXPECT_NEAR(l.rho, -0.2, 1e-12);
  EXPECT_NEAR(l.theta, 2.0 - M_PI, 1e-12);
  const ImageLine v = canonical({0.3, M_PI});  // vertical: theta = 0
  EXPECT_NEAR(v.theta, 0, 1e-12);
  EXPECT_NEAR(v.rho, -0.3, 1e-12);
  for (const ImageLine& in : kLines) {
    const ImageLine c = canonical(in);
    EXPECT_GT(c.theta, -M_PI);
    EXPECT_LE(c.theta, 0);
  }
}

TEST(ImageLine, BadInput) {
  EXPECT_THROW(canonical({INFINITY, 0}), std::invalid_argument);
  EXPECT_THROW(canonical({0.1, NAN}), std::invalid_argument);
  EXPECT_FALSE(normalized_line(0, 0, 5, Intrinsics{}).has_value());
  EXPECT_FALSE(normalized_line(1, 0, NAN, Intrinsics{}).has_value());
}

}  // namespace
}  // namespace hibre::lines
