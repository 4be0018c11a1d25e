#pragma once
// Old names of strict_yaml's StrictMap reader, left only for bench/barn's
// code (another engineer's part while it changed): the robot's and the
// simulator's own code uses strict_yaml/strict_map.hpp directly. To go
// once bench/barn does too.
#include "strict_yaml/strict_map.hpp"

namespace hibre::robot {

using strict_yaml::FileError;
using strict_yaml::line_of;
using strict_yaml::load_yaml_file;
using strict_yaml::StrictMap;

}  // namespace hibre::robot
