#pragma once
// The launcher's one error type: a process that cannot be started (binary
// missing or not executable, bad working directory, output file that cannot be
// opened), a bad restart policy, an unknown process name. The message names
// the process and the path.
#include <stdexcept>
#include <string>

namespace hibre::launcher {

class LaunchError : public std::runtime_error {
 public:
  explicit LaunchError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace hibre::launcher
