#pragma once
// The `robot` parameter that base and servo declare alike: a preset name or a
// geometry file, validated by loading it (a file that does not load is
// refused with its "file:line: what"). The one module-facing piece of the
// robot model; the rest of libs/robot stays a pure core.
#include <string>

#include "runtime/spec.hpp"

namespace hibre::robot {

inline const char* const kDefaultRobot = "hibre2bis";

// Declares the parameter `robot` on spec, default kDefaultRobot.
rt::Param<std::string> declare_robot_parameter(rt::ModuleSpec& spec, const std::string& doc);

}  // namespace hibre::robot
