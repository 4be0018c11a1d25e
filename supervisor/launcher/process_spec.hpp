#pragma once
// What to start: one child process of the launcher.
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "launcher/restart_policy.hpp"

namespace hibre::launcher {

struct ProcessSpec {
  std::string name;                        // unique among the launcher's processes
  std::vector<std::string> argv;           // argv[0]: a path, or a name looked up in PATH
  std::map<std::string, std::string> env;  // added to the launcher's environment (replacing)
  std::string working_dir;                 // empty: the launcher's own
  std::string output_path;                 // stdout+stderr appended here; empty: inherited
  RestartPolicy restart;
  std::chrono::milliseconds stop_grace{2000};  // SIGTERM, then SIGKILL after this
};

}  // namespace hibre::launcher
