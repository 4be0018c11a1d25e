#pragma once
// Robot geometry files (YAML). Keys, with the paper's symbols:
//
//   name: hibre2bis
//   wheel_radius: 0.1        # r (m)
//   half_axle: 0.25          # DY (m)
//   pan_axis_forward: 0.2    # DX (m), C to the pan axis along the base's x
//   camera_forward: 0.05     # a (m), optical centre ahead of the pan axis
//   camera_left: 0.0         # b (m), optical centre left of the pan axis
//   camera_height: 1.0       # optical centre above the floor (m)
//   footprint: {radius: 0.35}            # or {polygon: [[x, y], ...]} counter-clockwise, in B
//   wheel_speed_max: 5.0     # rad/s
//   wheel_accel_max: 10.0    # rad/s^2
//   pan_min: -2.5            # rad
//   pan_max: 2.5             # rad
//   pan_rate_max: 1.0        # rad/s
//
// All keys except name are required: a preset says every number it relies on.
// Errors are strict_yaml::Error ("file:line:col: path: what").
#include <string>

#include <yaml-cpp/yaml.h>

#include "robot/geometry.hpp"

namespace hibre::robot {

Geometry load_geometry(const std::string& path);
// `where` names the mapping in messages (e.g. "robot" inside a world file).
Geometry geometry_from_yaml(const YAML::Node& node, const std::string& file,
                            const std::string& where = "");

// The folder of the presets shipped with hibre (libs/robot/presets).
std::string presets_dir();
// Path of a preset by name ("hibre2bis", "pioneer_pan"); throws std::invalid_argument
// for a name that is not [a-z0-9_]+ or has no file.
std::string preset_path(const std::string& name);
Geometry load_preset(const std::string& name);
// A robot as a module's `robot` parameter names it: a preset name
// ([a-z0-9_]+, in libs/robot/presets) or a path to a YAML file. Throws
// with a message naming the file and what is wrong.
Geometry load_robot(const std::string& preset_or_path);

}  // namespace hibre::robot
