#include "world/world.hpp"

#include <cmath>

namespace hibre::world {

ObstacleMap build_obstacle_map(const World& world, double cell_size) {
  std::vector<Circle> circles;
  circles.reserve(world.circles.size());
  for (const auto& c : world.circles) circles.push_back(c.circle);
  std::vector<std::vector<Vec2>> polygons;
  polygons.reserve(world.walls.size() + world.polygons.size());
  for (const auto& w : world.walls) polygons.push_back(wall_rectangle(w.from, w.to, w.thickness));
  for (const auto& p : world.polygons) polygons.push_back(p.vertices);
  return ObstacleMap(std::move(circles), std::move(polygons), cell_size);
}

Eigen::Isometry3d world_T_plate(const Target& target) {
  const double c = std::cos(target.yaw), s = std::sin(target.yaw);
  Eigen::Matrix3d r;
  // Columns: x = y cross z (the viewer's left), y down, z the normal toward the viewer.
  r << s, 0, c,  //
      -c, 0, s,  //
      0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = target.centre;
  return t;
}

}  // namespace hibre::world
