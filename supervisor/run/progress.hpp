#pragma once
// The one line the supervisor keeps on stderr while a mission runs:
//   side-2 (3/8)  sim 12.35 s  wall 0.61 s  x20.2  | sick restarting
// Pure formatting.
#include <optional>
#include <string>

namespace hibre::supervisor {

struct Progress {
  std::string phase;  // "starting", "running", "stopping"
  std::string task;   // the task in progress, if any
  int task_index = 0; // 1-based
  int task_count = 0;
  int attempt = 0;
  std::optional<double> sim_s;  // simulated seconds since the mission started
  double wall_s = 0;            // wall seconds since the mission started
  std::string note;             // e.g. "sick restarting"
};

// The line, without newline or carriage return; at most `width` characters
// (cut with an ellipsis), so that a terminal never wraps it.
std::string progress_line(const Progress& p, size_t width = 100);

// sim / wall, or nullopt when either is unknown or the wall time is too
// short to say.
std::optional<double> real_time_factor(std::optional<double> sim_s, double wall_s);

}  // namespace hibre::supervisor
