#pragma once
// Small builders for scenes and poses, shared by tests and benchmarks (the
// simulator's worlds come from sim/world's to_scene instead).
//
// Plate frames: world_T_plate is a rigid (right-handed) transform and its
// +z_local is the normal toward the viewer, the printed face. So a viewer in
// front sees +x_local to the right and +y_local UP (x right, y down, z toward
// the viewer cannot all hold in a right-handed frame). The renderer uses
// world_T_plate literally; plate_facing builds that frame.
#include <Eigen/Geometry>

#include "render/scene.hpp"

namespace hibre::render {

// Camera at `position` looking horizontally along yaw (radians from +x_world,
// counter-clockwise seen from above), tilted down by `pitch` (radians), with
// the camera's x axis horizontal.
Eigen::Isometry3d camera_looking(const Eigen::Vector3d& position, double yaw, double pitch = 0);

// A plate centred at `centre` whose printed face looks along the horizontal
// direction `normal` (toward the viewer); x_local is horizontal.
Eigen::Isometry3d plate_facing(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal);

// The target of the paper: a square plate with 4 dots at (+-spacing/2,
// +-spacing/2) in the plate's frame.
Plate four_dot_plate(const Eigen::Isometry3d& world_T_plate, double size = 0.4,
                     double spacing = 0.2, double dot_radius = 0.02);

// A room of 8 m x 6 m (walls 2.5 m high, corner at the origin), four
// cylinders of 0.075 m radius and the four-dot plate on the wall x = 8,
// centred at (7.995, 3, 1). The benchmarks' "typical scene".
Scene typical_room();

}  // namespace hibre::render
