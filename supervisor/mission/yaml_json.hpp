#pragma once
// YAML -> JSON for request arguments and module parameters. Plain scalars
// follow YAML 1.2's core schema: true/false, null/~, integers, decimals; any
// other plain scalar, and every quoted one ("3", 'true'), is a string. So
// `duration: 4` is the number 4 and `label: "4"` the string "4".
// Values JSON cannot hold (.inf, .nan, integers beyond 64 bits) and explicit
// tags other than !!str are errors at their line.
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>

namespace hibre::mission {

nlohmann::json yaml_to_json(const YAML::Node& node, const std::string& file,
                            const std::string& what);

}  // namespace hibre::mission
