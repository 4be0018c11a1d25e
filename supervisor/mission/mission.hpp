#pragma once
// A mission, as read from supervisor/missions/*.yaml (see missions/README.md):
// the world, the modules to start, the clock, the tasks to sequence with their
// exception policies, and the success criteria. Plain data; read by
// parse_mission_file() (mission_parser.hpp), which validates everything.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mission/exception_policy.hpp"
#include "mission/mission_error.hpp"
#include "mission/success_criteria.hpp"

namespace hibre::mission {

enum class ClockMode { sim, wall };  // sim: lockstep ticks from the simulator (default)
const char* to_string(ClockMode mode);

// When the launcher restarts a module that died (maps onto
// hibre::launcher::RestartPolicy; kept separate so missions need no launcher).
struct RestartSpec {
  enum class When { never, on_failure, always };
  When when = When::never;
  int max_restarts = 3;
  double initial_delay_s = 0.5;
  double max_delay_s = 10.0;
  double factor = 2.0;
};
const char* to_string(RestartSpec::When when);

struct ModuleSpec {
  std::string name;    // also its LCM channel prefix: HIBRE/<name>/...
  std::string binary;  // a path, or a program name (looked up by the supervisor)
  nlohmann::json parameters = nlohmann::json::object();  // the module's attributes
  RestartSpec restart;
  SourceLocation where;  // of the module's entry, for later errors
};

struct Request {
  std::string module;
  std::string service;
  nlohmann::json args = nlohmann::json::object();  // the service's input, as JSON
};

struct TaskSpec {
  std::string name;  // unique; e.g. follow-wall, turn-corner, go-to-object
  Request request;
  double timeout_s = 0;      // > 0; each attempt has this long to reach DONE
  PolicyTable on_exception;  // overrides the mission's table
  SourceLocation where;
};

struct Mission {
  std::string name;  // `name:`, else the file's stem
  std::string description;
  std::string file;   // the file it was read from
  std::string world;  // as written: a name under sim/worlds/ or a path
  SourceLocation world_where;
  ClockMode clock = ClockMode::sim;
  SourceLocation clock_where;  // of `clock:`, or of the mission's map when it is not written
  double timeout_s = 0;  // > 0; the whole mission, from its first request
  int64_t seed = 1;      // the default seed (the CLI's --seed overrides it)
  std::vector<ModuleSpec> modules;
  std::vector<TaskSpec> tasks;  // at least one, in order
  PolicyTable on_exception;     // mission-wide defaults for every task
  std::optional<Request> stop;  // sent whenever the mission ends; default base.Stop
  SourceLocation stop_where;    // of `stop:`, or of the mission's map for the default
  SuccessCriteria success;

  const ModuleSpec* module(const std::string& module_name) const;  // null if absent
};

// Tasks that must agree: the servo's desired points (`s_star_px`) are one
// per dot the tracker tracks (`n_dots`), when both are in the mission, and
// never none. Throws MissionError at the servo's task, a bad argument, so
// that `check` refuses what the servo would refuse only at run time.
void check_point_counts(const Mission& m);

}  // namespace hibre::mission
