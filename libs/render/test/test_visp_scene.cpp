// The renderer against ViSP's vpImageSimulator (the benchmark's anchor) on
// the same rooms: the two must agree on almost every pixel.
#include <gtest/gtest.h>

#include "render/image_views.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"
#include "render/visp_scene.hpp"

namespace hibre::render {
namespace {

double agreement(const Scene& s, const Eigen::Isometry3d& T) {
  const Intrinsics k;
  Image8 ours;
  render(s, T, k, RenderOptions{}, ours);
  VispSceneSimulator visp(s, 16);
  vpImage<unsigned char> theirs;
  visp.render(T, k, theirs);
  int same = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u)
      same += (ours.at(u, v) == theirs[static_cast<unsigned>(v)][static_cast<unsigned>(u)]);
  return static_cast<double>(same) / (k.width * k.height);
}

TEST(AgainstVisp, SameRoomSamePixels) {
  Scene s = typical_room();
  s.walls[0].gray = 170;  // distinct walls, so that a wrong wall shows
  s.walls[2].gray = 130;
  const Scene no_cylinders = [&] {
    Scene c = s;
    c.cylinders.clear();
    return c;
  }();
  for (const auto& T : {camera_looking({5, 3, 1}, 0.0), camera_looking({2, 1.5, 1.2}, 0.7, 0.2),
                        camera_looking({6, 4, 0.6}, -2.5, -0.1)}) {
    EXPECT_GT(agreement(no_cylinders, T), 0.995);
  }
  // Cylinders as 16 facets in ViSP, without top caps, seen from below their
  // tops. ViSP drops the last pixel column of each quad (its ROI bound is
  // exclusive), which leaves gaps between facets: allow 2 %.
  for (const auto& T : {camera_looking({2, 3, 0.8}, 0.1), camera_looking({6, 4, 0.6}, -2.5, -0.1),
                        camera_looking({7, 1, 0.5}, 2.3, -0.1)}) {
    EXPECT_GT(agreement(s, T), 0.98);
  }
}

}  // namespace
}  // namespace hibre::render
