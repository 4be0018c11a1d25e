#pragma once
// The whole main() of a module process: parses the command line (--help
// prints the interface, --interface prints it as JSON, --param, --clock,
// --name, --remap, --lcm-url), then runs the module until SIGINT/SIGTERM.
#include <functional>
#include <string>
#include <vector>

#include "runtime/bus.hpp"
#include "runtime/module.hpp"
#include "runtime/spec.hpp"

namespace CLI {
class App;
}

namespace hibre::rt {

int module_main(ModuleSpec& spec, int argc, char** argv);

// What a module process that is more than a plain module adds to
// module_main, which keeps its options, parameters and signal handling. The
// simulator: a world file to load, and being the lockstep clock source
// (clock_source.hpp). Each hook is optional.
struct MainExtension {
  std::string default_clock = "wall";  // --clock when not given
  // Declares the process's own options (called after the standard ones).
  std::function<void(CLI::App&)> add_options;
  // After the parameters are applied, before the module exists: loads what
  // the options name and may complete the spec (e.g. its period). Throwing
  // is bad input: the message is printed and the process exits with 2.
  std::function<void(ModuleSpec&)> prepare;
  // Runs the module instead of Module::run(); returns the exit code.
  std::function<int(ModuleSpec&, Bus&, const ModuleOptions&)> run;
};
int module_main(ModuleSpec& spec, int argc, char** argv, const MainExtension& extension);

// Applies "NAME=JSON" assignments (a value that is not JSON is taken as a
// string) and a JSON object of parameters; throws std::runtime_error naming
// the parameter on a bad value. For processes with a main of their own.
void apply_parameters(Parameters& params, const std::vector<std::string>& assignments,
                      const std::string& json_object = "");

}  // namespace hibre::rt
