#pragma once
// The whole main() of a module process: parses the command line (--help
// prints the interface, --interface prints it as JSON, --param, --clock,
// --name, --remap, --lcm-url), then runs the module until SIGINT/SIGTERM.
#include <string>
#include <vector>

#include "spec.hpp"

namespace hibre::rt {

int module_main(ModuleSpec& spec, int argc, char** argv);

// Applies "NAME=JSON" assignments (a value that is not JSON is taken as a
// string) and a JSON object of parameters; throws std::runtime_error naming
// the parameter on a bad value. For processes with a main of their own.
void apply_parameters(Parameters& params, const std::vector<std::string>& assignments,
                      const std::string& json_object = "");

}  // namespace hibre::rt
