// The floor geometry against ViSP: the image of a floor line is vpLine's
// projection of the two planes that hold it (the floor and a vertical
// plane), read by vpFeatureBuilder into a vpFeatureLine; pixel lines against
// vpMeterPixelConversion.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpLine.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/visual_features/vpFeatureBuilder.h>
#include <visp3/visual_features/vpFeatureLine.h>

#include "lines/floor_line.hpp"

namespace hibre::lines {
namespace {

// ViSP's (rho, theta) of the floor line (d, a) seen by a camera at height h.
ImageLine visp_image(const FloorLine& f, double h) {
  vpLine line;
  // Floor: Y = h (y down); the vertical plane: X cos a - Z sin a - d = 0.
  line.setWorldCoordinates(0, 1, 0, -h, std::cos(f.a), 0, -std::sin(f.a), -f.d);
  line.track(vpHomogeneousMatrix());  // the camera frame is the world frame
  vpFeatureLine fl;
  vpFeatureBuilder::create(fl, line);
  return {fl.getRho(), fl.getTheta()};
}

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }

const double kHeights[] = {1.05, 0.4, 2.0};
const FloorLine kLines[] = {{-1.0, 0.0}, {1.0, 0.0},  {-1.0, 0.35}, {-0.6, -0.5}, {2.5, 0.8},
                            {0.8, -1.2}, {-3.0, 1.5}, {0.3, M_PI / 2}, {-0.3, M_PI / 2}};

TEST(FloorLine, ImageMatchesVispProjection) {
  for (double h : kHeights) {
    for (const FloorLine& f : kLines) {
      const ImageLine ours = image_of_floor_line(f, h);
      const ImageLine visp = canonical(visp_image(f, h));
      EXPECT_NEAR(ours.rho, visp.rho, 1e-9) << "d " << f.d << " a " << f.a << " h " << h;
      EXPECT_NEAR(angle_diff(ours.theta, visp.theta), 0, 1e-9) << "d " << f.d << " a " << f.a << " h " << h;
      // The convention: theta in (-pi, 0], the normal up (toward the horizon).
      EXPECT_GT(ours.theta, -M_PI);
      EXPECT_LE(ours.theta, 0);
      // Left (d < 0) is cos(theta) < 0, right cos(theta) > 0 (README).
      if (std::abs(std::cos(f.a)) > 1e-6) {
        EXPECT_EQ(std::cos(ours.theta) < 0, f.d < 0) << "d " << f.d << " a " << f.a;
      }
    }
  }
}

TEST(FloorLine, BackProjectionInvertsProjection) {
  for (double h : kHeights) {
    for (const FloorLine& f : kLines) {
      const FloorLine back = floor_line_of_image(image_of_floor_line(f, h), h);
      EXPECT_NEAR(back.d, f.d, 1e-9) << "h " << h;
      EXPECT_NEAR(back.a, f.a, 1e-9) << "h " << h;
      // ViSP's own (rho, theta), in whichever of the two pairs it gives.
      const FloorLine from_visp = floor_line_of_image(visp_image(f, h), h);
      EXPECT_NEAR(from_visp.d, f.d, 1e-9);
      EXPECT_NEAR(from_visp.a, f.a, 1e-9);
    }
  }
}

TEST(FloorLine, FloorPointsLieOnTheImageLine) {
  // Points of the floor line projected by ViSP's pinhole, in pixels.
  const vpCameraParameters cam(600, 610, 320, 240);
  const Intrinsics k{600, 610, 320, 240};
  for (const FloorLine& f : kLines) {
    const double h = 1.05;
    const PixelLine pl = pixel_line(image_of_floor_line(f, h), k);
    for (double s : {-2.0, 0.5, 3.0, 9.0}) {
      // X cos a - Z sin a = d: the foot (d cos a, -d sin a) plus s (sin a, cos a).
      const double X = f.d * std::cos(f.a) + s * std::sin(f.a), Z = -f.d * std::sin(f.a) + s * std::cos(f.a);
      if (Z < 0.1) continue;
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(cam, X / Z, h / Z, u, v);
      EXPECT_NEAR(pl.A * u + pl.B * v + pl.C, 0, 1e-9) << "d " << f.d << " a " << f.a << " s " << s;
    }
  }
}

TEST(FloorLine, PixelLinesMatchVisp) {
  const vpCameraParameters cam(600, 610, 320, 240);
  const Intrinsics k{600, 610, 320, 240};
  for (const FloorLine& f : kLines) {
    const ImageLine l = image_of_floor_line(f, 1.05);
    double rho_p = 0, theta_p = 0;
    vpMeterPixelConversion::convertLine(cam, l.rho, l.theta, rho_p, theta_p);
    // ViSP: u cos(theta_p) + v sin(theta_p) = rho_p; ours A u + B v + C = 0, (A, B) unit.
    const PixelLine p = pixel_line(l, k);
    const double sign = p.A * std::cos(theta_p) + p.B * std::sin(theta_p) > 0 ? 1 : -1;
    EXPECT_NEAR(p.A, sign * std::cos(theta_p), 1e-9);
    EXPECT_NEAR(p.B, sign * std::sin(theta_p), 1e-9);
    EXPECT_NEAR(p.C, -sign * rho_p, 1e-9);
    // And back to the normalized line.
    const auto back = normalized_line(p.A, p.B, p.C, k);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->rho, l.rho, 1e-9);
    EXPECT_NEAR(angle_diff(back->theta, l.theta), 0, 1e-9);
  }
}

TEST(FloorLine, FloorPointsOfPixels) {
  const vpCameraParameters cam(600, 610, 320, 240);
  const Intrinsics k{600, 610, 320, 240};
  for (double X : {-2.0, -0.3, 0.0, 1.5}) {
    for (double Z : {0.5, 2.6, 9.0}) {
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(cam, X / Z, 1.05 / Z, u, v);
      const auto p = floor_point_of_pixel(u, v, k, 1.05);
      ASSERT_TRUE(p.has_value());
      EXPECT_NEAR(p->X, X, 1e-9);
      EXPECT_NEAR(p->Z, Z, 1e-9);
    }
  }
  EXPECT_FALSE(floor_point_of_pixel(100, 240, k, 1.05).has_value());  // the horizon
  EXPECT_FALSE(floor_point_of_pixel(100, 100, k, 1.05).has_value());
  EXPECT_THROW(floor_point_of_pixel(100, 300, k, 0), std::invalid_argument);
}

TEST(FloorLine, BadInputThrows) {
  EXPECT_THROW(image_of_floor_line({1, 0}, 0), std::invalid_argument);
  EXPECT_THROW(image_of_floor_line({1, 0}, -1), std::invalid_argument);
  EXPECT_THROW(image_of_floor_line({NAN, 0}, 1), std::invalid_argument);
  EXPECT_THROW(image_of_floor_line({0, M_PI / 2}, 1), std::invalid_argument);
  EXPECT_THROW(floor_line_of_image({0, -M_PI / 2}, 1.05), std::invalid_argument);  // the horizon
  EXPECT_THROW(floor_line_of_image({0.1, 0.3}, 0), std::invalid_argument);
  EXPECT_THROW(canonical({INFINITY, 0}), std::invalid_argument);
  EXPECT_FALSE(normalized_line(0, 0, 5, Intrinsics{}).has_value());
}

TEST(FloorLine, CanonicalKeepsTheLine) {
  const ImageLine l = canonical({0.2, 2.0});  // normal pointing down: flipped
  EXPECT_NEAR(l.rho, -0.2, 1e-12);
  EXPECT_NEAR(l.theta, 2.0 - M_PI, 1e-12);
  const ImageLine v = canonical({0.3, M_PI});  // vertical: theta = 0
  EXPECT_NEAR(v.theta, 0, 1e-12);
  EXPECT_NEAR(v.rho, -0.3, 1e-12);
}

}  // namespace
}  // namespace hibre::lines
