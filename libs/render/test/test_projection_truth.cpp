// Dot centres in rendered frames against the pinhole projection and against
// the exact centre of the projected ellipse; projection against ViSP.
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>

#include "measure.hpp"
#include "render/projection.hpp"
#include "raycast_oracle.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"

namespace hibre::render {
namespace {

vpHomogeneousMatrix to_visp(const Eigen::Isometry3d& T) {
  vpHomogeneousMatrix M;
  for (unsigned int r = 0; r < 4; ++r)
    for (unsigned int c = 0; c < 4; ++c) M[r][c] = T.matrix()(r, c);
  return M;
}

TEST(Projection, MatchesVispPointProjection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  const Intrinsics k{580, 610, 317.5, 243.25, 640, 480};
  const vpCameraParameters cam(k.px, k.py, k.u0, k.v0);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Isometry3d T =
        camera_looking(Eigen::Vector3d(U(rng), U(rng), 1 + U(rng)), 3 * U(rng), 0.5 * U(rng));
    const Eigen::Vector3d pw = T * Eigen::Vector3d(U(rng), U(rng), 2 + U(rng));  // in front
    vpPoint p(pw.x(), pw.y(), pw.z());
    p.track(to_visp(T.inverse(Eigen::Isometry)));
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(cam, p.get_x(), p.get_y(), u, v);
    const auto q = project_to_pixel(T, k, pw);
    ASSERT_TRUE(q);
    EXPECT_NEAR(q->x(), u, 1e-9);
    EXPECT_NEAR(q->y(), v, 1e-9);
  }
  EXPECT_FALSE(project_to_pixel(Eigen::Isometry3d::Identity(), k, Eigen::Vector3d(0, 0, -1)));
}

struct View {
  const char* name;
  Eigen::Isometry3d world_T_camera;
  bool operating_range;  // depth >= ~1 m: the pinhole-projection check applies
};

// The plate at the origin of the world facing -x (viewers on the -x side).
std::vector<View> views() {
  auto roll = [](Eigen::Isometry3d T, double a) {
    T.linear() = T.linear() * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
  };
  return {
      {"frontal 1 m", camera_looking({-1.0, 0.0, 1.0}, 0.0), true},
      {"frontal 3 m off-centre", camera_looking({-3.0, 0.4, 1.2}, 0.05, 0.03), true},
      {"oblique 50 deg 1.5 m", camera_looking({-1.5 * std::cos(0.87), 1.5 * std::sin(0.87), 1.0}, -0.87), true},
      {"rolled 0.4 rad, pitched", roll(camera_looking({-1.2, -0.3, 1.4}, 0.2, 0.3), 0.4), true},
      {"close oblique 0.5 m", camera_looking({-0.33, 0.38, 1.0}, -0.85), false},
  };
}

Scene plate_scene() {
  Scene s;
  s.plates.push_back(four_dot_plate(plate_facing({0, 0, 1}, {-1, 0, 0})));
  return s;
}

TEST(DotCentres, MatchProjectedEllipseAndPinholeProjection) {
  const Scene s = plate_scene();
  const Intrinsics k;
  Image8 img;
  for (const View& view : views()) {
    render(s, view.world_T_camera, k, RenderOptions{}, img);
    for (const Dot& d : s.plates[0].dots) {
      const auto w = test::dot_window(view.world_T_camera, k, s.plates[0], d, 3);
      ASSERT_TRUE(w[0] >= 0 && w[1] >= 0 && w[2] < k.width && w[3] < k.height) << view.name;
      const test::DotMeasure m = test::measure_dot(img, w[0], w[1], w[2], w[3], 240, 20);
      const test::ProjectedDisk truth = test::project_disk(view.world_T_camera, k, s.plates[0], d);
      const auto centre = project_to_pixel(view.world_T_camera, k, dot_centre_world(s.plates[0], d));
      ASSERT_TRUE(centre);
      SCOPED_TRACE(view.name);
      // The renderer is exact up to sampling and 8-bit rounding.
      EXPECT_LT((m.centroid - truth.ellipse_centre).norm(), 0.05);
      EXPECT_NEAR(m.area, truth.area, 0.02 * truth.area + 0.5);
      const double bias = (truth.ellipse_centre - *centre).norm();
      if (view.operating_range) {
        EXPECT_LT((m.centroid - *centre).norm(), 0.5);
        EXPECT_LT(bias, 0.25) << "perspective bias of the disk centroid";
      } else {
        // Close and oblique: the disk's centroid is measurably off the
        // projection of its centre; the oracle must account for it.
        EXPECT_GT(bias, 0.2);
      }
    }
  }
}

TEST(DotCentres, SurviveBlurAndNoiseWithinHalfPixel) {
  const Scene s = plate_scene();
  const Intrinsics k;
  RenderOptions o;
  o.blur_sigma = 0.8;
  o.noise_sigma = 4;
  Image8 img;
  const View view = views()[0];
  for (uint64_t seed = 0; seed < 5; ++seed) {
    o.noise_seed = seed;
    render(s, view.world_T_camera, k, o, img);
    for (const Dot& d : s.plates[0].dots) {
      const auto w = test::dot_window(view.world_T_camera, k, s.plates[0], d, 4);
      const auto m = test::measure_dot(img, w[0], w[1], w[2], w[3], 240, 20);
      const auto centre = project_to_pixel(view.world_T_camera, k, dot_centre_world(s.plates[0], d));
      EXPECT_LT((m.centroid - *centre).norm(), 0.5) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace hibre::render
