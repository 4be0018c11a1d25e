#pragma once
// `hibre bench barn`: the BARN protocol on the whole stack, as plain data.
// A campaign is worlds x trials; each trial is one `hibre run MISSION --world
// W --seed S --out DIR` (barn_runner_main.cpp starts them), judged here from
// its ground truth (HIBRE_SIM/truth in run.lcmlog, read by truth_log.hpp):
// never from the modules' own claims, as the supervisor's summary.
//
// Shards: trial i of the campaign's list belongs to shard (i mod N) + 1 of N,
// so that any engine (a Slurm job array, GNU parallel) runs `--shard K/N`
// anywhere and `merge` puts the parts back into one barn.json.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "barn/protocol.hpp"
#include "world/barn.hpp"

namespace hibre::barn {

// --worlds: "all", "eval" (the protocol's evaluation worlds), or a list of
// indices and ranges "0,6,10-12"; empty: "eval" for a 300-world file (BARN's
// own), else "all". Throws std::invalid_argument saying what is wrong.
std::vector<int> select_worlds(const std::string& spec, int world_count, const Protocol& p);

struct Shard {
  int k = 1, n = 1;  // this is shard k of n, 1 <= k <= n
};
// "K/N"; throws std::invalid_argument.
Shard parse_shard(const std::string& text);

struct RunPlan {
  int world = 0;  // index in the grid file
  int trial = 0;  // 0 .. trials-1
  uint32_t seed = 0;
  std::string name;  // "w<world>-t<trial>": its run folder and world file
};
// Worlds x trials, world-major, seeds base_seed + trial; only the shard's.
std::vector<RunPlan> plan_trials(const std::vector<int>& worlds, int trials, uint32_t base_seed,
                                   const Shard& shard);

// The world file of a trial: the grid `index` of `grids` (an absolute path),
// the robot preset, the protocol's start and goal, and a 4-dot target plate
// kPlateBehindGoal behind the goal (for the servo's last leg).
inline constexpr double kPlateBehindGoal = 1.5;  // m, along the start-to-goal line
std::string world_file_text(const std::string& grids, int index, const std::string& robot, const Protocol& p);

// One sample of the simulator's ground truth.
struct TruthSample {
  double time = 0;  // s since the run's first sample
  double x = 0, y = 0;
  bool collision = false;
};

struct RunResult {
  RunPlan plan;
  std::string outcome;  // "success", "collision", "timeout", or "failed" (the run gave no truth)
  double time = 0;      // s to the outcome
  double path_length = 0;  // m travelled to the outcome (ground truth)
  double reference_length = 0;  // L (A* on the grid)
  double score = 0;
  std::string run_dir, message;
};
// BARN's rules on the truth (protocol.hpp's decided(): collision wins, then
// the goal's radius, then the time limit). No samples: "failed".
RunResult judge(const RunPlan& plan, const std::vector<TruthSample>& truth, const Protocol& p,
                  double reference_length);

// barn.json: success_rate, collision_rate, timeout_rate, score (means over
// trials; a failed run counts as a timeout), worlds (one entry per trial),
// and what the campaign was (grids, mission, shard).
nlohmann::json to_json(const std::vector<RunResult>& results, const nlohmann::json& about);
// Merges partial barn.json documents (shards): the union of their trials,
// rates recomputed. Throws std::invalid_argument naming the part that is
// not a barn.json or a trial that two parts both hold.
nlohmann::json merge(const std::vector<std::pair<std::string, nlohmann::json>>& parts);

// The table people read: one line per world, then the rates and the score.
std::string table(const nlohmann::json& barn);

}  // namespace hibre::barn
