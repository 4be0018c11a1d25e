#pragma once
// Asks a module's binary for its interface before the run starts: runs it
// with its run's command line plus `--interface` and reads the JSON it
// prints (stdout; stderr is discarded). So a mission is checked against the
// modules' real services, input types and parameters before anything runs.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hibre::supervisor {

// Throws std::runtime_error saying what went wrong (cannot start, no exit
// within timeout_s — then the process is killed —, non-zero exit, not JSON).
nlohmann::json probe_interface(const std::vector<std::string>& argv, double timeout_s = 10.0);

}  // namespace hibre::supervisor
