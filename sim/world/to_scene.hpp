#pragma once
// The world as the renderer sees it (libs/render/scene.hpp).
//
// - Each wall gives the 4 vertical faces of its rectangle, each polygon one
//   face per edge, in counter-clockwise order: the outward normal is on the
//   right of p0 -> p1. Prism tops are not in the contract (no horizontal faces).
// - Each circle is a Cylinder.
// - Each target is a Plate with world_T_plate = world_T_plate(target) (z its
//   normal toward the viewer, y down, x = y cross z, which is the viewer's
//   LEFT). World files give dots as seen from the front (x to the viewer's
//   right), so a dot at (x, y) there is at (-x, y) in the plate's frame.
#include "render/scene.hpp"
#include "world/world.hpp"

namespace hibre::world {

hibre::render::Scene to_scene(const World& world);

}  // namespace hibre::world
