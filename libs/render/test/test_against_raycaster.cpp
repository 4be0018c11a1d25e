// The scan-converting renderer against a brute-force ray caster on random
// rooms, obstacles, plates and camera poses (including poses a few
// centimetres from a wall, where the near-plane clipping matters).
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "raycast_oracle.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"

namespace hibre::render {
namespace {

Scene random_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  Scene s = typical_room();
  s.cylinders.clear();
  s.plates.clear();
  for (size_t i = 0; i < s.walls.size(); ++i) {
    s.walls[i].gray = static_cast<uint8_t>(150 + 20 * i);
    s.walls[i].height = 1.5 + 1.5 * U(rng);
  }
  for (int i = 0; i < 6; ++i) {
    Cylinder c;
    c.centre = {0.5 + 7 * U(rng), 0.5 + 5 * U(rng)};
    c.radius = 0.05 + 0.3 * U(rng);
    c.height = 0.3 + 2 * U(rng);
    c.gray = static_cast<uint8_t>(70 + 10 * i);
    s.cylinders.push_back(c);
  }
  // A plate on each wall (a few mm off it) and one standing free.
  const Eigen::Vector3d on_wall[4][2] = {{{4, 0.005, 1.2}, {0, 1, 0}}, {{7.995, 3, 1}, {-1, 0, 0}},
                                         {{3, 5.995, 0.8}, {0, -1, 0}}, {{0.005, 2, 1.4}, {1, 0, 0}}};
  for (const auto& pw : on_wall) s.plates.push_back(four_dot_plate(plate_facing(pw[0], pw[1]), 0.6, 0.3, 0.05));
  s.plates.push_back(four_dot_plate(
      plate_facing({1 + 6 * U(rng), 1 + 4 * U(rng), 0.5 + U(rng)}, {std::cos(6.3 * U(rng)), std::sin(6.3 * U(rng)), 0}),
      0.5, 0.25, 0.04));
  s.plates.back().gray = 230;
  return s;
}

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  Eigen::Isometry3d T =
      camera_looking({0.03 + 7.94 * U(rng), 0.03 + 5.94 * U(rng), 0.1 + 2 * U(rng)},
                     6.3 * U(rng), 1.2 * (U(rng) - 0.5));
  T.linear() = T.linear() * Eigen::AngleAxisd(0.6 * (U(rng) - 0.5), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

void compare(const Scene& s, const Eigen::Isometry3d& T, const char* what, int case_index) {
  const Intrinsics k;
  RenderOptions o;
  o.near_plane = 0.02;
  Image8 img;
  render(s, T, k, o, img);
  int edge_pixels = 0, mismatches = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const int g = test::raycast_gray(s, T, k, u, v, o.near_plane);
      if (g == img.at(u, v)) continue;
      // A pixel that straddles an edge (parts of it see different surfaces)
      // may take any gray between them: anti-aliased dots do.
      // 5 x 5 samples over the pixel's square, its border included, catch
      // the thin slivers of very oblique dots.
      int lo = 255, hi = 0;
      for (int a = 0; a < 5; ++a) {
        for (int b = 0; b < 5; ++b) {
          const int c = test::raycast_gray(s, T, k, u - 0.5 + a / 4.0, v - 0.5 + b / 4.0, o.near_plane);
          lo = std::min(lo, c), hi = std::max(hi, c);
        }
      }
      if (lo != hi && lo <= img.at(u, v) && img.at(u, v) <= hi) {
        ++edge_pixels;
      } else {
        ++mismatches;
      }
    }
  }
  // Elsewhere the renderer must agree with the ray caster, but for the rare
  // pixel centre that lies within rounding of a silhouette.
  EXPECT_LE(mismatches, 5) << what << " case " << case_index << " (" << edge_pixels
                           << " edge pixels differ legitimately)";
}

TEST(AgainstRaycaster, RandomRoomsAndPoses) {
  std::mt19937 rng(2024);
  for (int n = 0; n < 12; ++n) {
    const Scene s = random_scene(rng);
    compare(s, random_pose(rng), "random", n);
  }
}

TEST(AgainstRaycaster, CameraAgainstWallsAndObstacles) {
  std::mt19937 rng(5);
  const Scene s = random_scene(rng);
  // Centimetres from a wall, looking along it or at it; above a cylinder.
  compare(s, camera_looking({0.03, 3, 1}, 0.2), "along wall x=0", 0);
  compare(s, camera_looking({7.97, 3, 1}, 0.1), "facing wall x=8 at 3 cm", 1);
  compare(s, camera_looking({4, 0.04, 2.5}, 1.0, 0.7), "above the walls, looking down", 2);
  compare(s, camera_looking({-1, -1, 1}, 0.6), "outside the room, corner", 3);
  Cylinder c = s.cylinders[0];
  compare(s, camera_looking({c.centre.x(), c.centre.y() - c.radius - 0.03, 1.0}, M_PI / 2 + 0.3),
          "next to a cylinder", 4);
}

}  // namespace
}  // namespace hibre::render
