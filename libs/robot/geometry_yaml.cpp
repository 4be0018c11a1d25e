#include "robot/geometry_yaml.hpp"

#include <fstream>
#include <regex>
#include <stdexcept>

#include "strict_yaml/load.hpp"
#include "strict_yaml/map.hpp"

#ifndef HIBRE_ROBOT_PRESETS_DIR
#error "HIBRE_ROBOT_PRESETS_DIR must be defined by the build"
#endif

namespace hibre::robot {

using strict_yaml::Error;
using strict_yaml::Map;

namespace {

Footprint footprint_from(const Map& m) {
  Footprint f;
  const bool circle = m.has("radius"), polygon = m.has("polygon");
  if (circle == polygon) m.fail_here("needs exactly one of 'radius' or 'polygon'");
  if (circle) {
    f.radius = m.positive("radius");
  } else {
    f.polygon = m.points("polygon");
  }
  return f;
}

}  // namespace

Geometry geometry_from_yaml(const YAML::Node& node, const std::string& file,
                            const std::string& where) {
  const Map m(node, file, where,
              {"name", "wheel_radius", "half_axle", "pan_axis_forward", "camera_forward", "camera_left",
               "camera_height", "footprint", "wheel_speed_max", "wheel_accel_max", "pan_min", "pan_max",
               "pan_rate_max"});
  Geometry g;
  g.name = m.optional_text("name").value_or(g.name);
  g.wheel_radius = m.positive("wheel_radius");
  g.half_axle = m.positive("half_axle");
  g.pan_axis_forward = m.number("pan_axis_forward");
  g.camera_forward = m.number("camera_forward");
  g.camera_left = m.number("camera_left");
  g.camera_height = m.positive("camera_height");
  g.footprint = footprint_from(m.map("footprint", {"radius", "polygon"}));
  g.wheel_speed_max = m.positive("wheel_speed_max");
  g.wheel_accel_max = m.positive("wheel_accel_max");
  g.pan_min = m.number("pan_min");
  g.pan_max = m.number("pan_max");
  g.pan_rate_max = m.positive("pan_rate_max");
  try {
    validate(g);
  } catch (const GeometryError& e) {
    // Point at the key the check names ("footprint.polygon" -> "footprint").
    const std::string key = e.field().substr(0, e.field().find('.'));
    throw Error(m.where(key), m.path(e.field()) + ": " + e.detail());
  }
  return g;
}

Geometry load_geometry(const std::string& path) {
  return geometry_from_yaml(strict_yaml::load_file(path), path);
}

std::string presets_dir() { return HIBRE_ROBOT_PRESETS_DIR; }

std::string preset_path(const std::string& name) {
  const bool ok_name = !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") ==
                                            std::string::npos;
  if (!ok_name) {
    throw std::invalid_argument("robot preset name '" + name + "' must be made of [a-z0-9_]");
  }
  const std::string path = presets_dir() + "/" + name + ".yaml";
  if (!std::ifstream(path)) {
    throw std::invalid_argument("no robot preset '" + name + "' (looked for " + path + ")");
  }
  return path;
}

Geometry load_preset(const std::string& name) { return load_geometry(preset_path(name)); }

Geometry load_robot(const std::string& preset_or_path) {
  static const std::regex preset_name("[a-z0-9_]+");
  if (std::regex_match(preset_or_path, preset_name)) return load_preset(preset_or_path);
  return load_geometry(preset_or_path);
}

}  // namespace hibre::robot
