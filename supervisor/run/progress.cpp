#include "run/progress.hpp"

#include <cstdio>

namespace hibre::supervisor {

std::optional<double> real_time_factor(std::optional<double> sim_s, double wall_s) {
  if (!sim_s || !(wall_s > 0.05)) return std::nullopt;
  return *sim_s / wall_s;
}

std::string progress_line(const Progress& p, size_t width) {
  std::string line;
  char buf[160];
  if (!p.task.empty()) {
    line = p.task;
    std::snprintf(buf, sizeof buf, " (%d/%d", p.task_index, p.task_count);
    line += buf;
    if (p.attempt > 1) line += ", attempt " + std::to_string(p.attempt);
    line += ")";
  } else {
    line = p.phase;
  }
  if (p.sim_s) {
    std::snprintf(buf, sizeof buf, "  sim %.2f s", *p.sim_s);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, "  wall %.2f s", p.wall_s);
  line += buf;
  if (auto rtf = real_time_factor(p.sim_s, p.wall_s)) {
    std::snprintf(buf, sizeof buf, "  x%.1f real time", *rtf);
    line += buf;
  }
  if (!p.note.empty()) line += "  | " + p.note;
  if (line.size() > width && width >= 3) line = line.substr(0, width - 3) + "...";
  return line;
}

}  // namespace hibre::supervisor
