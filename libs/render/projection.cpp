#include "render/projection.hpp"

namespace hibre::render {

std::optional<Eigen::Vector2d> project_to_pixel(const Eigen::Isometry3d& world_T_camera,
                                                const Intrinsics& intrinsics,
                                                const Eigen::Vector3d& p_world, double min_depth) {
  const Eigen::Vector3d p = world_T_camera.inverse(Eigen::Isometry) * p_world;
  if (!(p.z() > min_depth)) return std::nullopt;
  return Eigen::Vector2d(intrinsics.px * p.x() / p.z() + intrinsics.u0,
                         intrinsics.py * p.y() / p.z() + intrinsics.v0);
}

Eigen::Vector3d dot_centre_world(const Plate& plate, const Dot& dot) {
  return plate.world_T_plate * Eigen::Vector3d(dot.centre.x(), dot.centre.y(), 0.0);
}

std::array<Eigen::Vector3d, 4> plate_corners_world(const Plate& plate) {
  const double hw = plate.width / 2, hh = plate.height / 2;
  return {plate.world_T_plate * Eigen::Vector3d(-hw, -hh, 0),
          plate.world_T_plate * Eigen::Vector3d(hw, -hh, 0),
          plate.world_T_plate * Eigen::Vector3d(hw, hh, 0),
          plate.world_T_plate * Eigen::Vector3d(-hw, hh, 0)};
}

}  // namespace hibre::render
