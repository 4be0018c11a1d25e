#pragma once
// What a run starts, decided before anything starts: each module's command
// line, output file and restart policy, and who takes part in the lockstep.
// Pure (no LCM, no processes): the supervisor hands the specs to the launcher.
//
// Command lines (missions/README.md):
//   a module   <binary> --name <name> --clock <sim|wall> [--params '<JSON>']
//   the sim    <binary> --world <file> --clock <sim|wall> [--modules <m1,m2,...,supervisor>]
//                       --params '<JSON with the run's seed>'
// The sim is the lockstep clock source: under the sim clock it waits for
// every other module and for the supervisor itself, which acknowledges ticks
// like a module so that the simulator never runs ahead of the sequencer and
// the recorder. Every process gets HIBRE_RUN_DIR=<out_dir> in its
// environment.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "launcher/process_spec.hpp"
#include "mission/mission.hpp"

namespace hibre::supervisor {

inline const char* const kSupervisorName = "supervisor";  // its name in the lockstep
inline const char* const kSimModule = "sim";              // the simulator's module name

struct RunSettings {
  mission::ClockMode clock = mission::ClockMode::sim;  // the mission's, or wall with --realtime
  std::optional<int64_t> seed;  // --seed; else the sim's own `seed` parameter, else the mission's
  std::string world_file;       // resolved (mission::resolve_world)
  std::string out_dir;          // module outputs go to <out_dir>/<name>.log
  std::string bin_dir;          // the build's bin/, searched before PATH
  std::string path_env;         // the PATH to search next
};

struct ModuleLaunch {
  std::string name;
  bool is_sim = false;
  bool lockstep = false;  // acknowledges the sim's ticks (every module but the sim, sim clock)
  launcher::ProcessSpec process;
};

struct RunPlan {
  std::vector<ModuleLaunch> modules;  // start order: the modules, then the sim
  bool lockstep = false;              // sim clock: the sim is the clock source
  std::vector<std::string> lockstep_members;  // whom the sim waits for (incl. the supervisor)
  int64_t seed = 1;                           // the seed the sim gets

  const ModuleLaunch* find(const std::string& name) const;  // null if absent
};

// Throws MissionError (at the offending line) when a binary cannot be found,
// when the sim clock has no module `sim` to be its clock source, or when a
// module takes the supervisor's name.
RunPlan plan_run(const mission::Mission& mission, const RunSettings& settings);

// The executable of a mission's `binary`: a path (with a '/') is taken
// relative to `base_dir` (the mission file's folder); a name is looked up in
// `bin_dir`, then in each folder of `path_env`. nullopt when none is an
// executable file.
std::optional<std::string> find_binary(const std::string& binary, const std::string& base_dir,
                                       const std::string& bin_dir, const std::string& path_env);

launcher::RestartPolicy to_launcher_policy(const mission::RestartSpec& restart);

}  // namespace hibre::supervisor
