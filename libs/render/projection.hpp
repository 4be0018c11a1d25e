#pragma once
// Pinhole projection with hibre's camera convention (ViSP's: x right, y down,
// z along the optical axis) and pixel convention (pixel (u, v) = (column,
// row) has its centre at integer coordinates, as vpImagePoint and vpDot2).
// Used by the renderer, and by the simulator to publish ground truth.
#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "render/scene.hpp"

namespace hibre::render {

// Pixel of a world point, or nothing when the point is not in front of the
// camera (depth <= min_depth). The pixel may lie outside the image.
std::optional<Eigen::Vector2d> project_to_pixel(const Eigen::Isometry3d& world_T_camera,
                                                const Intrinsics& intrinsics,
                                                const Eigen::Vector3d& p_world,
                                                double min_depth = 1e-9);

// World position of a dot's centre (the plate's local frame has x right,
// y down, z toward the viewer).
Eigen::Vector3d dot_centre_world(const Plate& plate, const Dot& dot);

// World positions of a plate's corners, at local (-w/2, -h/2), (w/2, -h/2),
// (w/2, h/2), (-w/2, h/2). Seen from the front (+z_local side) +y_local is up
// (see scene_builders.hpp), so these are bottom-left, bottom-right, top-right,
// top-left for a plate built by plate_facing.
std::array<Eigen::Vector3d, 4> plate_corners_world(const Plate& plate);

}  // namespace hibre::render
