#pragma once
// The strict YAML reader of the robot presets and world files now lives in
// libs/strict_yaml (strict_yaml/strict_map.hpp), shared by every file
// format; these names keep the robot's and the simulator's code as it was.
#include "strict_yaml/strict_map.hpp"

namespace hibre::robot {

using strict_yaml::FileError;
using strict_yaml::line_of;
using strict_yaml::load_yaml_file;
using strict_yaml::StrictMap;

}  // namespace hibre::robot
