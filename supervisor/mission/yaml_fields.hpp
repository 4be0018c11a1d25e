#pragma once
// The missions' strict reader of YAML maps lives in libs/strict_yaml
// (strict_yaml/fields.hpp), beside the presets' and worlds' StrictMap;
// these names keep the mission parser's code as it was.
#include "mission/mission_error.hpp"
#include "strict_yaml/fields.hpp"

namespace hibre::mission {

using strict_yaml::as_bool;
using strict_yaml::as_integer;
using strict_yaml::as_number;
using strict_yaml::as_string;
using strict_yaml::location;
using strict_yaml::nearest;
using strict_yaml::YamlFields;

}  // namespace hibre::mission
