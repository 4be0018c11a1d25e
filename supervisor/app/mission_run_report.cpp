// MissionRun's reports: the progress line while it runs, summary.json and
// the last lines at the end.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>

#include "app/mission_run.hpp"
#include "safe_text/safe_text.hpp"
#include "run/progress.hpp"

namespace hibre::supervisor {
namespace {
namespace fs = std::filesystem;

// Writes `text` to a temporary file beside `path`, then renames it: a
// reader (or a full disk) sees the whole file or none, never a torn one.
bool write_atomically(const fs::path& path, const std::string& text, std::string* error) {
  const fs::path tmp = path.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  bool ok = f != nullptr;
  errno = 0;
  if (ok) ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (ok) ok = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int write_errno = errno;
  if (f != nullptr && std::fclose(f) != 0 && ok) ok = false;
  if (ok && std::rename(tmp.c_str(), path.c_str()) == 0) return true;
  *error = std::strerror(write_errno != 0 ? write_errno : errno != 0 ? errno : EIO);
  std::remove(tmp.c_str());
  return false;
}

}  // namespace

void MissionRun::show_progress() {
  Progress p;
  p.phase = state_.phase() == Phase::running ? "running" : "stopping";
  if (const mission::TaskRecord* r = seq_.current()) {
    p.task = r->name;
    p.attempt = r->attempts;
    p.task_count = static_cast<int>(seq_.records().size());
    for (size_t i = 0; i < seq_.records().size(); ++i)
      if (&seq_.records()[i] == r) p.task_index = static_cast<int>(i) + 1;
  }
  if (auto now = sim_now_s(); now && state_.sim_start()) p.sim_s = *now - *state_.sim_start();
  p.wall_s = state_.wall_start() ? wall_s() - *state_.wall_start() : 0;
  for (const auto& m : state_.down_modules()) p.note += (p.note.empty() ? "" : ", ") + m + " down";
  console_.progress(progress_line(p));
}

std::string MissionRun::log_tail(const std::string& module) const {
  const fs::path path = fs::path(config_.out_dir) / (module + ".log");
  std::ifstream in(path);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# hibre-launcher:", 0) == 0) continue;
    lines.push_back(line);
    if (lines.size() > 6) lines.pop_front();
  }
  std::string out = "; " + path.string();
  if (lines.empty()) return out + " is empty";
  out += " ends with:";
  for (const auto& l : lines) out += "\n    " + l;
  return out;
}

int MissionRun::write_summary() {
  SummaryInput in;
  in.mission = &mission_;
  in.clock = config_.plan.lockstep ? "sim" : "wall";
  in.seed = config_.plan.seed;
  in.world_file = config_.world_file;
  in.outcome = state_.ended() ? state_.outcome() : std::string(mission::outcome::aborted);
  in.message = state_.message();
  in.tasks = &seq_.records();
  in.task_clock = &task_clock_;
  in.figures = meter_.figures();
  in.has_truth = meter_.figures().samples > 0;
  if (state_.sim_start() && state_.sim_end())
    in.sim_time_s = *state_.sim_end() - *state_.sim_start();
  if (state_.wall_start())
    in.wall_time_s = state_.wall_end().value_or(wall_s()) - *state_.wall_start();
  in.startup_wall_s = state_.wall_start().value_or(wall_s());
  for (const auto& p : launcher_.processes()) {
    ModuleReport r;
    r.name = p.name;
    r.pids = state_.pids(p.name);
    r.restarts = p.restarts;
    r.state = launcher::to_string(p.state);
    r.last_exit = p.last_exit ? p.last_exit->describe() : "";
    r.log = fs::path(p.output_path).filename().string();
    r.peak_rss_kb = p.peak_rss_kb;
    r.cpu_user_s = p.cpu_user_s;
    r.cpu_sys_s = p.cpu_sys_s;
    in.modules.push_back(std::move(r));
  }
  in.log_file = "run.lcmlog";
  in.log_events = recorder_->events();
  in.log_channels = recorder_->channels();
  std::error_code size_error;  // the file as written (LCM's event headers included)
  const auto log_size = fs::file_size(fs::path(config_.out_dir) / "run.lcmlog", size_error);
  in.log_bytes = size_error ? recorder_->bytes() : static_cast<int64_t>(log_size);
  if (!recorder_->filter().empty()) in.log_filter = recorder_->filter().to_json();
  if (recorder_->failed()) {
    in.log_error = "writing it failed (" + recorder_->error() + ")";
    in.log_lost = recorder_->lost();
  }

  const nlohmann::json summary = make_summary(in);
  const fs::path path = fs::path(config_.out_dir) / "summary.json";
  std::string write_error;
  const bool written = write_atomically(path, safe_text::dump_json(summary, 2) + "\n", &write_error);
  const bool success = summary["success"].get<bool>() && written;
  std::string figures;
  char buf[256];
  if (!summary["sim_time_s"].is_null() && !summary["real_time_factor"].is_null()) {
    std::snprintf(buf, sizeof buf, "sim %.2f s in %.2f s wall (x%.1f real time)",
                  summary["sim_time_s"].get<double>(), summary["wall_time_s"].get<double>(),
                  summary["real_time_factor"].get<double>());
    figures += buf;
  }
  if (!summary["path_length_m"].is_null()) {
    std::snprintf(buf, sizeof buf, "; path %.3f m, min clearance %.3f m, %lld collision(s)",
                  summary["path_length_m"].get<double>(),
                  summary["min_clearance_m"].is_null() ? 0.0 : summary["min_clearance_m"].get<double>(),
                  static_cast<long long>(summary["collisions"].get<int64_t>()));
    figures += buf;
  }
  console_.line(std::string(success ? "SUCCESS" : "FAILURE") + ": outcome " + in.outcome +
                (figures.empty() ? "" : "; " + figures));
  for (const auto& f : summary["failed_criteria"]) console_.line("  failed: " + f.get<std::string>());
  if (recorder_->failed()) {
    console_.line("ERROR: the log is incomplete: writing it failed (" + recorder_->error() +
                  "); it holds the first " + std::to_string(recorder_->events()) + " messages, " +
                  std::to_string(recorder_->lost()) + " were lost");
  }
  if (written) {
    console_.line("log " + recorder_->path() + " (" + std::to_string(recorder_->events()) +
                  " messages); summary " + path.string());
  } else {
    console_.line("ERROR: the summary is lost: cannot write " + path.string() + " (" +
                  write_error + "); log " + recorder_->path() + " (" +
                  std::to_string(recorder_->events()) + " messages)");
  }
  return state_.exit_code(success);
}

}  // namespace hibre::supervisor
