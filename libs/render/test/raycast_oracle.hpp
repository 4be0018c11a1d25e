#pragma once
// Test oracle: a brute-force ray caster written independently of the
// renderer's scan conversion. Samples one ray per pixel centre and returns the
// gray of the nearest surface (dots sampled at the centre, no anti-aliasing).
#include <Eigen/Geometry>

#include "render/scene.hpp"

namespace hibre::render::test {

int raycast_gray(const Scene& scene, const Eigen::Isometry3d& world_T_camera,
                 const Intrinsics& k, double u, double v, double near_plane);

// The exact image of a dot (a disk) under the pinhole: its boundary is an
// ellipse (a conic) whose centre is NOT the projection of the disk's centre.
struct ProjectedDisk {
  Eigen::Vector2d ellipse_centre;  // pixels
  double area;                     // pixels^2
};
ProjectedDisk project_disk(const Eigen::Isometry3d& world_T_camera, const Intrinsics& k,
                           const Plate& plate, const Dot& dot);

}  // namespace hibre::render::test
