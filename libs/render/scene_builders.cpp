#include "render/scene_builders.hpp"

#include <cmath>
#include <stdexcept>

namespace hibre::render {

Eigen::Isometry3d camera_looking(const Eigen::Vector3d& position, double yaw, double pitch) {
  const Eigen::Vector3d z(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                          -std::sin(pitch));
  const Eigen::Vector3d x(std::sin(yaw), -std::cos(yaw), 0.0);  // right of the view, horizontal
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = position;
  return T;
}

Eigen::Isometry3d plate_facing(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d z = normal.normalized();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (!(up.cross(z).norm() > 1e-9)) {
    throw std::invalid_argument("plate_facing: the normal must not be vertical");
  }
  const Eigen::Vector3d x = up.cross(z).normalized();  // the viewer's right
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << x, z.cross(x), z;
  T.translation() = centre;
  return T;
}

Plate four_dot_plate(const Eigen::Isometry3d& world_T_plate, double size, double spacing,
                     double dot_radius) {
  Plate p;
  p.world_T_plate = world_T_plate;
  p.width = p.height = size;
  const double h = spacing / 2;
  for (const auto& [a, b] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}}) {
    Dot d;
    d.centre = Eigen::Vector2d(a, b);
    d.radius = dot_radius;
    p.dots.push_back(d);
  }
  return p;
}

Scene typical_room() {
  Scene s;
  const Eigen::Vector2d c[4] = {{0, 0}, {8, 0}, {8, 6}, {0, 6}};
  for (int i = 0; i < 4; ++i) {
    WallFace w;
    w.p0 = c[i];
    w.p1 = c[(i + 1) % 4];
    s.walls.push_back(w);
  }
  for (const auto& [x, y] : {std::pair{4.0, 2.2}, {5.0, 3.8}, {6.2, 2.5}, {3.0, 4.5}}) {
    Cylinder cyl;
    cyl.centre = Eigen::Vector2d(x, y);
    s.cylinders.push_back(cyl);
  }
  s.plates.push_back(
      four_dot_plate(plate_facing(Eigen::Vector3d(7.995, 3, 1), Eigen::Vector3d(-1, 0, 0))));
  return s;
}

}  // namespace hibre::render
