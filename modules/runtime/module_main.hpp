#pragma once
// The whole main() of a module process: parses the command line (--help
// prints the interface, --interface prints it as JSON, --param, --clock,
// --name, --remap, --lcm-url), then runs the module until SIGINT/SIGTERM.
#include "spec.hpp"

namespace hibre::rt {

int module_main(ModuleSpec& spec, int argc, char** argv);

}  // namespace hibre::rt
