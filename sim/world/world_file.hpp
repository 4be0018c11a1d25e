#pragma once
// World files (sim/worlds/*.yaml). Every key below is checked: unknown keys,
// wrong types, NaN/inf, out-of-range values and missing fields are
// strict_yaml::Error "file:line:col: path: what", and so are a file over 1 MB (not even
// parsed), an empty one, coordinates beyond 10 km and a start in collision.
// A start the walls do not enclose is a warning (World::warnings).
// Units: metres, radians, gray levels 0-255.
//
//   name: corridor                      # optional, default: the file's stem
//   robot:
//     preset: hibre2bis                 # libs/robot/presets/<preset>.yaml ...
//     # file: robots/mine.yaml          # ... or a geometry file (relative to this file)
//     start: {x: 0, y: 0, theta: 0, pan: 0}   # theta, pan optional (0); must not collide
//   appearance: {floor_gray: 60, background_gray: 150}   # optional
//   walls:                              # optional; rectangles extruded to height
//     - {from: [0, 1], to: [10, 1], thickness: 0.1, height: 2.5, gray: 200}
//   polygons:                           # optional; simple, either orientation
//     - {vertices: [[2, 0], [3, 0], [3, 0.5]], height: 1.0, gray: 120}
//   circles:                            # optional; vertical cylinders
//     - {centre: [4, 0], radius: 0.2, height: 1.0, gray: 90}
//   barn:                               # optional; a BARN grid's cylinders (r = 0.075)
//     grids: barn/barn_grids_300.txt    # relative to this file, or absolute
//     world: 0                          # the world's index in that file
//     containment: true                 # add the protocol's containment cylinders
//     height: 1.0
//     gray: 90
//   targets:                            # optional; vertical plates with dots
//     - centre: [5, 0, 1.0]             # plate centre (m)
//       yaw: 3.14159                    # direction the plate faces (toward the viewer)
//       width: 0.4
//       height: 0.4
//       gray: 240
//       dots: {spacing: 0.2, radius: 0.02, gray: 20}   # 4 dots on a square (default), or
//       # dots: [{at: [-0.1, -0.1], radius: 0.02, gray: 20}, ...]
//   goal: {position: [-2.25, 13.0], radius: 1.0}       # optional
//
// Dots are placed as seen from the front of the plate: x to the viewer's
// right, y down, origin at the plate's centre; the square layout lists them
// top-left, top-right, bottom-right, bottom-left. Walls and polygons must
// contrast with the floor (|gray - floor_gray| >= 20) so that the wall/floor
// boundary is visible to the camera (the follow-wall task tracks it).
#include <string>

#include "world/world.hpp"

namespace hibre::world {

inline constexpr int kMinBoundaryContrast = 20;

World load_world(const std::string& path);

}  // namespace hibre::world
