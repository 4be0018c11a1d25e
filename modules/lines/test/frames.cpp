#include "frames.hpp"

#include <cmath>

#include "render/projection.hpp"
#include "render/scene_builders.hpp"

namespace hibre::lines::test {

render::Scene wall_scene(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, uint8_t wall_gray, uint8_t floor_gray) {
  render::Scene s;
  s.floor_gray = floor_gray;
  s.background_gray = 150;
  s.walls.push_back({p0, p1, 2.5, wall_gray});
  return s;
}

Eigen::Isometry3d camera_at(double x, double y, double yaw) {
  return render::camera_looking(Eigen::Vector3d(x, y, kCameraHeight), yaw, 0);
}

WallFrame render_wall(const render::Scene& scene, const Eigen::Isometry3d& world_T_camera,
                      const render::RenderOptions& options) {
  WallFrame f;
  const render::Intrinsics k;
  render::render(scene, world_T_camera, k, options, f.image);
  const render::WallFace& w = scene.walls.at(0);
  // The boundary's (infinite) line images on the plane through the optical
  // centre that holds it: normal N = a x b in the camera frame, and the image
  // line N . (x, y, 1) = 0, whatever the depths of a and b.
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  const Eigen::Vector3d a = camera_T_world * Eigen::Vector3d(w.p0.x(), w.p0.y(), 0);
  const Eigen::Vector3d b = camera_T_world * Eigen::Vector3d(w.p1.x(), w.p1.y(), 0);
  const Eigen::Vector3d n = a.cross(b);
  const double s = std::hypot(n.x(), n.y());
  f.truth = canonical({-n.z() / s, std::atan2(n.y() / s, n.x() / s)});
  f.end_px = render::project_to_pixel(world_T_camera, k, Eigen::Vector3d(w.p1.x(), w.p1.y(), 0), 0.1);
  return f;
}

LineConfig config(Side side) {
  const render::Intrinsics k;
  LineConfig c;
  c.camera = {k.px, k.py, k.u0, k.v0};
  c.side = side;
  return c;
}

double pixel_distance_at_row(const ImageLine& a, const ImageLine& b, double v, const Intrinsics& k) {
  auto u_at = [&](const ImageLine& l) {
    const PixelLine p = pixel_line(l, k);  // A u + B v + C = 0
    return -(p.B * v + p.C) / p.A;
  };
  return std::abs(u_at(a) - u_at(b));
}

}  // namespace hibre::lines::test
