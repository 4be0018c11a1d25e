#include "frames.hpp"

#include "render/projection.hpp"

namespace hibre::tracker::test {

TruthFrame render_frame(const render::Scene& scene, const Eigen::Isometry3d& world_T_camera,
                        const render::RenderOptions& options) {
  TruthFrame f;
  const render::Intrinsics k;
  render::render(scene, world_T_camera, k, options, f.image);
  // four_dot_plate's dots are (-h,-h), (h,-h), (h,h), (-h,h) in the plate's
  // frame, whose +y is up for a viewer in front: seen upright they are
  // bottom-left, bottom-right, top-right, top-left.
  const render::Plate& p = scene.plates.at(0);
  const int order[4] = {3, 2, 1, 0};
  for (int k2 = 0; k2 < 4; ++k2) {
    f.truth[static_cast<size_t>(k2)] =
        render::project_to_pixel(world_T_camera, k, render::dot_centre_world(p, p.dots.at(static_cast<size_t>(order[k2]))));
  }
  return f;
}

TrackerConfig default_config() {
  const render::Intrinsics k;
  TrackerConfig c;
  c.camera = {k.px, k.py, k.u0, k.v0};
  return c;
}

}  // namespace hibre::tracker::test
