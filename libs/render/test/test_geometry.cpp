// Occlusion, points behind the camera, the wall/floor boundary and the
// horizon, against analytic answers (projections computed with ViSP).
#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPoint.h>

#include "render/projection.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"

namespace hibre::render {
namespace {

Eigen::Isometry3d rolled(Eigen::Isometry3d T, double a) {
  T.linear() = T.linear() * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// ViSP's projection of a world point: (u, v) and depth.
Eigen::Vector3d visp_project(const Eigen::Isometry3d& world_T_camera, const Intrinsics& k,
                             const Eigen::Vector3d& pw) {
  vpHomogeneousMatrix cMw;
  const Eigen::Matrix4d m = world_T_camera.inverse(Eigen::Isometry).matrix();
  for (unsigned int r = 0; r < 4; ++r)
    for (unsigned int c = 0; c < 4; ++c) cMw[r][c] = m(r, c);
  vpPoint p(pw.x(), pw.y(), pw.z());
  p.track(cMw);
  double u = 0, v = 0;
  vpMeterPixelConversion::convertPoint(vpCameraParameters(k.px, k.py, k.u0, k.v0), p.get_x(),
                                       p.get_y(), u, v);
  return {u, v, p.get_Z()};
}

int count_gray(const Image8& img, uint8_t g) {
  int n = 0;
  for (uint8_t p : img.data) n += (p == g);
  return n;
}

TEST(Occlusion, CylinderInFrontOfPlateHidesItsDots) {
  Scene s = typical_room();
  s.cylinders.clear();
  const Plate& plate = s.plates[0];
  const Intrinsics k;
  const Eigen::Isometry3d T = camera_looking({5.0, 3.05, 1.0}, 0.0);
  // A cylinder on the line of sight of dot 0, half-way to the plate.
  const Eigen::Vector3d d0 = dot_centre_world(plate, plate.dots[0]);
  const Eigen::Vector3d c = T.translation() + 0.75 * (d0 - T.translation());
  Cylinder cyl;
  cyl.centre = c.head<2>();
  cyl.height = 1.5;
  s.cylinders.push_back(cyl);
  Image8 img;
  render(s, T, k, RenderOptions{}, img);
  int hidden = 0, seen = 0;
  for (const Dot& d : plate.dots) {
    // Distance, in the floor plane, from the cylinder's axis to the sight line.
    const Eigen::Vector3d dw = dot_centre_world(plate, d);
    const Eigen::Vector2d o = T.translation().head<2>(), dir = (dw - T.translation()).head<2>();
    const Eigen::Vector2d rel = cyl.centre - o;
    const double dist = std::abs(dir.x() * rel.y() - dir.y() * rel.x()) / dir.norm();
    const Eigen::Vector2d px = *project_to_pixel(T, k, dw);
    const uint8_t g = img.at(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
    if (dist < cyl.radius - 0.01) {
      EXPECT_EQ(g, cyl.gray);
      ++hidden;
    } else if (dist > cyl.radius + d.radius + 0.01) {
      EXPECT_EQ(g, d.gray);
      ++seen;
    }
  }
  EXPECT_GE(hidden, 1);
  EXPECT_GE(seen, 1);
}

TEST(Clipping, NothingBehindTheCameraIsDrawn) {
  Scene s;  // plate and cylinder behind the camera, where a missing depth test would mirror them
  s.floor_gray = 60;
  s.plates.push_back(four_dot_plate(plate_facing({1, 3, 1}, {1, 0, 0}), 0.8));
  Cylinder c;
  c.centre = {2.0, 3.0};
  c.height = 3;
  c.gray = 111;
  s.cylinders.push_back(c);
  const Intrinsics k;
  Image8 img;
  render(s, camera_looking({4, 3, 1}, 0.0), k, RenderOptions{}, img);
  EXPECT_EQ(count_gray(img, 240), 0);
  EXPECT_EQ(count_gray(img, 20), 0);
  EXPECT_EQ(count_gray(img, 111), 0);
  // The same objects turned to face the camera are drawn: the test can fail.
  render(s, camera_looking({4, 3, 1}, M_PI), k, RenderOptions{}, img);
  EXPECT_GT(count_gray(img, 240), 1000);
  EXPECT_GT(count_gray(img, 111), 1000);
}

// For each wall: its base segment, clipped to depth >= 0.05, projected with
// ViSP; in every column it spans (away from its ends), the rows in a band of
// kBand pixels above the line are wall and those below are floor.
constexpr int kBand = 12;
void check_boundary(const Scene& s, const Eigen::Isometry3d& T, const Intrinsics& k,
                    const Image8& img, int& columns_checked) {
  for (const WallFace& w : s.walls) {
    const Eigen::Vector3d a(w.p0.x(), w.p0.y(), 0), b(w.p1.x(), w.p1.y(), 0);
    const double za = visp_project(T, k, a).z(), zb = visp_project(T, k, b).z();
    double s0 = 0, s1 = 1;  // depth is affine along the segment
    const double zmin = 0.05;
    if (za < zmin && zb < zmin) continue;
    if (za < zmin) s0 = (zmin - za) / (zb - za);
    if (zb < zmin) s1 = (zmin - za) / (zb - za);
    const Eigen::Vector3d p = visp_project(T, k, a + s0 * (b - a));
    const Eigen::Vector3d q = visp_project(T, k, a + s1 * (b - a));
    const double umin = std::min(p.x(), q.x()), umax = std::max(p.x(), q.x());
    // Away from the corners: there a rolled camera shows the next wall above
    // this wall's base line.
    const int skip = 2 * kBand;
    for (int u = std::max(0, static_cast<int>(umin) + skip); u <= std::min(k.width - 1, static_cast<int>(umax) - skip); ++u) {
      const double vb = p.y() + (u - p.x()) * (q.y() - p.y()) / (q.x() - p.x());
      if (vb < kBand || vb > k.height - 1 - kBand) continue;
      // The wall's top must be out of the band (its projection, at this column's
      // point of the base segment).
      const double s_at = s0 + (s1 - s0) * (u - p.x()) / (q.x() - p.x());
      const Eigen::Vector3d base = a + s_at * (b - a);
      const Eigen::Vector3d top = visp_project(T, k, base + Eigen::Vector3d(0, 0, w.height));
      if (top.z() <= 0 || top.y() > vb - 2 * kBand) continue;
      ++columns_checked;
      for (int v = static_cast<int>(vb) - kBand; v <= static_cast<int>(vb) + kBand; ++v) {
        if (v < vb - 1e-3) {
          ASSERT_EQ(img.at(u, v), w.gray) << "column " << u << " row " << v << " boundary " << vb;
        } else if (v > vb + 1e-3) {
          ASSERT_EQ(img.at(u, v), s.floor_gray) << "column " << u << " row " << v << " boundary " << vb;
        }
      }
    }
  }
}

TEST(WallFloorBoundary, MatchesTheProjectedBaseLine) {
  Scene s = typical_room();
  s.cylinders.clear();
  s.plates.clear();
  const uint8_t grays[4] = {200, 180, 160, 140};
  for (size_t i = 0; i < 4; ++i) s.walls[i].gray = grays[i];
  const Intrinsics k;
  Image8 img;
  int columns = 0;
  for (const Eigen::Isometry3d& T :
       {camera_looking({2, 2.5, 0.9}, 0.6, 0.15), rolled(camera_looking({6, 1, 1.2}, -0.9, 0.3), 0.25),
        camera_looking({7.9, 0.5, 0.5}, M_PI / 2, 0.05),  // along a wall that passes behind the camera
        rolled(camera_looking({1, 5, 1.6}, -1.2, 0.5), -0.3)}) {
    render(s, T, k, RenderOptions{}, img);
    check_boundary(s, T, k, img, columns);
  }
  EXPECT_GT(columns, 1500);
}

TEST(Horizon, MatchesTheLineThroughTheVanishingPoints) {
  Scene s;  // floor only
  const Intrinsics k;
  Image8 img;
  for (const Eigen::Isometry3d& T :
       {camera_looking({0, 0, 1}, 0.3, 0.1), rolled(camera_looking({0, 0, 2}, -1, -0.2), 0.3),
        rolled(camera_looking({1, 2, 0.3}, 2, 0.05), -0.5)}) {
    render(s, T, k, RenderOptions{}, img);
    // Vanishing points of two horizontal directions: far points along them.
    const Eigen::Vector3d c = T.translation();
    const Eigen::Vector3d f = T.linear().col(2);
    const Eigen::Vector3d h1 = Eigen::Vector3d(f.x(), f.y(), 0).normalized();
    const Eigen::Vector3d h2 = Eigen::Vector3d::UnitZ().cross(h1);
    const Eigen::Vector3d p = visp_project(T, k, c + 1e9 * (h1 + 0.3 * h2));
    const Eigen::Vector3d q = visp_project(T, k, c + 1e9 * (h1 - 0.3 * h2));
    int checked = 0;
    for (int u = 0; u < k.width; ++u) {
      const double vh = p.y() + (u - p.x()) * (q.y() - p.y()) / (q.x() - p.x());
      for (int v = 0; v < k.height; ++v) {
        if (v < vh - 1e-3) {
          ASSERT_EQ(img.at(u, v), s.background_gray) << u << "," << v << " horizon " << vh;
        } else if (v > vh + 1e-3) {
          ASSERT_EQ(img.at(u, v), s.floor_gray) << u << "," << v << " horizon " << vh;
        }
        ++checked;
      }
    }
    EXPECT_EQ(checked, k.width * k.height);
    EXPECT_GT(count_gray(img, s.floor_gray), 10000);
    EXPECT_GT(count_gray(img, s.background_gray), 10000);
  }
}

}  // namespace
}  // namespace hibre::render
