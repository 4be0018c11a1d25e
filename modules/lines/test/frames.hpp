#pragma once
// Test frames of walls from the renderer (libs/render) with their truth: the
// projected wall/floor boundary and the wall's end.
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "lines/config.hpp"
#include "lines/image_line.hpp"
#include "render/image8.hpp"
#include "render/render.hpp"
#include "render/scene.hpp"
#include "image_codec/gray_view.hpp"

namespace hibre::lines::test {

constexpr double kCameraHeight = 1.05;  // hibre2bis's camera, as in hibre-sim

// A floor (gray 60) and one wall face from p0 to p1 (gray 200, 2.5 m high).
render::Scene wall_scene(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, uint8_t wall_gray = 200,
                         uint8_t floor_gray = 60);

// The camera at (x, y, kCameraHeight), optical axis horizontal along yaw
// (radians from +x, counter-clockwise).
Eigen::Isometry3d camera_at(double x, double y, double yaw);

struct WallFrame {
  render::Image8 image;
  ImageLine truth;                         // the boundary's line, canonical
  std::optional<Eigen::Vector2d> end_px;   // the projection of the wall's end p1 (when in front)
};

// Renders the scene and projects the boundary of its first wall.
WallFrame render_wall(const render::Scene& scene, const Eigen::Isometry3d& world_T_camera,
                      const render::RenderOptions& options = {});

inline image_codec::GrayView view(const render::Image8& img) {
  return image_codec::GrayView(img.data.data(), img.width, img.height);
}

// The tracker's config for render::Intrinsics{}.
LineConfig config(Side side);

// |a - b| for angles (rad), in [0, pi].
inline double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

// The distance between two lines where they cross the image's row v (pixels).
double pixel_distance_at_row(const ImageLine& a, const ImageLine& b, double v, const Intrinsics& k);

}  // namespace hibre::lines::test
