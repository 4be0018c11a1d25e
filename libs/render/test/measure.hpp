#pragma once
// Test helpers: measure a dark dot on a bright plate in a rendered image.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "render/image8.hpp"
#include "render/projection.hpp"
#include "render/scene.hpp"

namespace hibre::render::test {

struct DotMeasure {
  Eigen::Vector2d centroid{0, 0};
  double area = 0;  // sum of coverage estimates, pixels^2
};

// Coverage-weighted centroid: weight (bright - I) / (bright - dark) over the
// pixel rectangle [u0, u1] x [v0, v1].
inline DotMeasure measure_dot(const Image8& img, int u0, int v0, int u1, int v1, int bright,
                              int dark) {
  DotMeasure m;
  double su = 0, sv = 0;
  for (int v = std::max(0, v0); v <= std::min(img.height - 1, v1); ++v) {
    for (int u = std::max(0, u0); u <= std::min(img.width - 1, u1); ++u) {
      const double w = static_cast<double>(bright - img.at(u, v)) / (bright - dark);
      m.area += w;
      su += w * u;
      sv += w * v;
    }
  }
  if (m.area > 0) m.centroid = Eigen::Vector2d(su / m.area, sv / m.area);
  return m;
}

// Pixel rectangle around a dot: its bounding square on the plate, projected,
// plus a margin. Requires the square to be in front of the camera.
inline std::array<int, 4> dot_window(const Eigen::Isometry3d& world_T_camera, const Intrinsics& k,
                                     const Plate& p, const Dot& d, int margin) {
  double umin = 1e9, vmin = 1e9, umax = -1e9, vmax = -1e9;
  for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    const Eigen::Vector3d pw =
        p.world_T_plate * Eigen::Vector3d(d.centre.x() + a * d.radius, d.centre.y() + b * d.radius, 0);
    const auto q = project_to_pixel(world_T_camera, k, pw);
    if (!q) return {0, 0, -1, -1};
    umin = std::min(umin, q->x()), umax = std::max(umax, q->x());
    vmin = std::min(vmin, q->y()), vmax = std::max(vmax, q->y());
  }
  return {static_cast<int>(std::floor(umin)) - margin, static_cast<int>(std::floor(vmin)) - margin,
          static_cast<int>(std::ceil(umax)) + margin, static_cast<int>(std::ceil(vmax)) + margin};
}

}  // namespace hibre::render::test
