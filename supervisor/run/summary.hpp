#pragma once
// summary.json: what a run ended with (outcome, success and the criteria that
// failed), its figures (from the ground truth, see figures.hpp), its tasks,
// its modules' processes and its log. Pure: everything is handed in.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/mission.hpp"
#include "mission/sequencer.hpp"
#include "run/figures.hpp"

namespace hibre::supervisor {

// The simulated time at which each task started and ended. Under the sim
// clock the sequencer's own times are simulated already; under the wall
// clock they are wall seconds, so the supervisor notes the simulated time
// whenever a record gains a start or an end.
class TaskClock {
 public:
  void observe(const std::vector<mission::TaskRecord>& records, std::optional<double> sim_s);
  std::optional<double> duration(size_t task) const;  // end - start, simulated

 private:
  struct Marks {
    std::optional<double> start, end;
  };
  std::vector<Marks> marks_;
};

struct ModuleReport {
  std::string name;
  std::vector<int> pids;  // every process of the module, restarts included
  int restarts = 0;
  std::string state;      // the launcher's last state
  std::string last_exit;  // "exited with code 0", "killed by signal 9 (SIGKILL)", ""
  std::string log;        // its output file, relative to the run folder
  long peak_rss_kb = 0;   // largest peak resident size of its ended processes (0: none ended)
  double cpu_user_s = 0;  // CPU seconds of its ended processes, user and kernel
  double cpu_sys_s = 0;
};

struct SummaryInput {
  const mission::Mission* mission = nullptr;
  std::string clock;  // "sim" or "wall"
  int64_t seed = 1;
  std::string world_file;
  std::string outcome;  // the sequencer's
  std::string message;
  const std::vector<mission::TaskRecord>* tasks = nullptr;
  const TaskClock* task_clock = nullptr;
  Figures figures;
  bool has_truth = false;  // a simulator's truth was measured
  std::optional<double> sim_time_s;  // simulated time from the mission's start to its end
  double wall_time_s = 0;            // wall time over the same span
  double startup_wall_s = 0;         // from the supervisor's start to the mission's
  std::vector<ModuleReport> modules;
  std::string log_file;  // relative to the run folder
  int64_t log_events = 0;
  std::map<std::string, int64_t> log_channels;  // messages per channel
  int64_t log_bytes = 0;                        // of the messages recorded
  nlohmann::json log_filter;  // null, or LogFilter::to_json(): what was left out
  // Why the log could not be written whole (a full disk), empty when it was;
  // then log_lost messages are missing from its end and the run is no success.
  std::string log_error;
  int64_t log_lost = 0;
};

// The figures as the success criteria read them.
mission::RunFigures run_figures(const SummaryInput& in);

// The whole summary, with `success` and `failed_criteria` from the
// mission's success criteria.
nlohmann::json make_summary(const SummaryInput& in);

}  // namespace hibre::supervisor
