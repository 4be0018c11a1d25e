#pragma once
// A mission file that cannot be run: what is wrong and where, as
// "file:line:column: message" (line and column 1-based, as editors count).
// The one error of hibre's strict YAML files (libs/strict_yaml), so that a
// mission, a world and a robot preset are refused alike.
#include "strict_yaml/error.hpp"

namespace hibre::mission {

using SourceLocation = strict_yaml::Mark;
using MissionError = strict_yaml::Error;

}  // namespace hibre::mission
