#include "world/to_scene.hpp"

namespace hibre::world {

namespace {

void add_faces(const std::vector<Vec2>& loop, double height, uint8_t gray, render::Scene& scene) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    render::WallFace f;
    f.p0 = loop[i];
    f.p1 = loop[(i + 1) % loop.size()];
    f.height = height;
    f.gray = gray;
    scene.walls.push_back(f);
  }
}

}  // namespace

render::Scene to_scene(const World& world) {
  render::Scene scene;
  scene.floor_gray = world.appearance.floor_gray;
  scene.background_gray = world.appearance.background_gray;
  for (const auto& w : world.walls) add_faces(wall_rectangle(w.from, w.to, w.thickness), w.height, w.gray, scene);
  for (const auto& p : world.polygons) add_faces(p.vertices, p.height, p.gray, scene);
  for (const auto& c : world.circles) {
    render::Cylinder cyl;
    cyl.centre = c.circle.centre;
    cyl.radius = c.circle.radius;
    cyl.height = c.height;
    cyl.gray = c.gray;
    scene.cylinders.push_back(cyl);
  }
  for (const auto& t : world.targets) {
    render::Plate plate;
    plate.world_T_plate = world_T_plate(t);
    plate.width = t.width;
    plate.height = t.height;
    plate.gray = t.gray;
    for (const auto& d : t.dots) {
      render::Dot dot;
      dot.centre = Vec2(-d.centre.x(), d.centre.y());
      dot.radius = d.radius;
      dot.gray = d.gray;
      plate.dots.push_back(dot);
    }
    scene.plates.push_back(plate);
  }
  return scene;
}

}  // namespace hibre::world
