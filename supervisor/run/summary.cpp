#include "run/summary.hpp"

#include <cmath>
#include <limits>

namespace hibre::supervisor {
namespace {

using nlohmann::json;

template <class T>
json or_null(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

// Rounded for people reading the file; far below what anything measures.
double tidy(double v) { return std::round(v * 1e6) / 1e6; }
json tidy(const std::optional<double>& v) { return v ? json(tidy(*v)) : json(nullptr); }

// The figures about the target's dots apply only to a mission that has a
// target to bring to desired points (a servo task's s_star_px): a world may
// hold a target that a mission driving past it never looks for, and its
// frames "out of view" then mean nothing.
bool has_target(const SummaryInput& in) {
  return in.has_truth && in.mission && desired_points(*in.mission).has_value();
}

}  // namespace

void TaskClock::observe(const std::vector<mission::TaskRecord>& records,
                        std::optional<double> sim_s) {
  if (marks_.size() < records.size()) marks_.resize(records.size());
  if (!sim_s) return;
  for (size_t i = 0; i < records.size(); ++i) {
    if (records[i].start_s && !marks_[i].start) marks_[i].start = sim_s;
    if (records[i].end_s && !marks_[i].end) marks_[i].end = sim_s;
  }
}

std::optional<double> TaskClock::duration(size_t task) const {
  if (task >= marks_.size() || !marks_[task].start || !marks_[task].end) return std::nullopt;
  return *marks_[task].end - *marks_[task].start;
}

mission::RunFigures run_figures(const SummaryInput& in) {
  mission::RunFigures r;
  r.outcome = in.outcome;
  r.collisions = in.figures.collisions;
  r.sim_time_s = in.sim_time_s.value_or(0);
  if (in.has_truth) {
    // No clearance measured with a truth: nothing to approach, so any
    // minimum clearance is kept (the summary says null, not 1e9).
    r.min_clearance_m =
        in.figures.min_clearance_m.value_or(std::numeric_limits<double>::infinity());
    r.final_distance_from_start_m = in.figures.final_distance_from_start_m;
  }
  if (has_target(in)) {
    r.features_out_of_view_frames = in.figures.features_out_of_view_frames;
    r.final_feature_error_px = in.figures.final_feature_error_px;
  }
  return r;
}

json make_summary(const SummaryInput& in) {
  const mission::Mission& m = *in.mission;
  std::vector<std::string> failed = mission::failed_criteria(m.success, run_figures(in));
  // A run whose record is lost cannot be shown to have succeeded.
  if (!in.log_error.empty())
    failed.push_back("the log is incomplete: " + in.log_error + "; " +
                     std::to_string(in.log_lost) + " message(s) lost");
  const Figures& f = in.figures;
  json s;
  s["mission"] = m.name;
  s["mission_file"] = m.file;
  s["success"] = failed.empty();
  s["outcome"] = in.outcome;
  s["message"] = in.message;
  s["failed_criteria"] = failed;
  s["sim_time_s"] = tidy(in.sim_time_s);
  s["wall_time_s"] = tidy(in.wall_time_s);
  s["real_time_factor"] =
      in.sim_time_s && in.wall_time_s > 0 ? json(tidy(*in.sim_time_s / in.wall_time_s)) : json(nullptr);
  s["path_length_m"] = in.has_truth ? json(tidy(f.path_length_m)) : json(nullptr);
  s["min_clearance_m"] = in.has_truth ? tidy(f.min_clearance_m) : json(nullptr);
  s["collisions"] = in.has_truth ? json(f.collisions) : json(nullptr);
  const bool target = has_target(in);
  s["features_out_of_view_frames"] = target ? or_null(f.features_out_of_view_frames) : json(nullptr);
  s["final_feature_error_px"] = target ? tidy(f.final_feature_error_px) : json(nullptr);
  s["final_distance_from_start_m"] = in.has_truth ? tidy(f.final_distance_from_start_m) : json(nullptr);
  s["camera_frames"] = f.camera_frames;
  if (f.first_collision_utime) {
    s["first_collision"] = {{"sim_time_s", tidy(static_cast<double>(*f.first_collision_utime) * 1e-6)},
                            {"with", f.first_collision_with}};
  }
  json tasks = json::array();
  if (in.tasks) {
    for (size_t i = 0; i < in.tasks->size(); ++i) {
      const mission::TaskRecord& r = (*in.tasks)[i];
      json t{{"name", r.name},
             {"outcome", r.outcome},
             {"sim_time_s", in.task_clock ? tidy(in.task_clock->duration(i)) : json(nullptr)},
             {"attempts", r.attempts}};
      if (!r.exception.empty()) {
        t["exception"] = r.exception;
        t["message"] = r.message;
      }
      tasks.push_back(std::move(t));
    }
  }
  s["tasks"] = std::move(tasks);
  s["clock"] = in.clock;
  s["seed"] = in.seed;
  s["world"] = in.world_file;
  s["startup_wall_time_s"] = tidy(in.startup_wall_s);
  json modules = json::array();
  for (const auto& mr : in.modules) {
    json entry = {{"name", mr.name},   {"pids", mr.pids},           {"restarts", mr.restarts},
                  {"state", mr.state}, {"last_exit", mr.last_exit}, {"log", mr.log}};
    // Peak resident size (VmHWM) over the run, known once the process ended.
    if (mr.peak_rss_kb > 0) {
      entry["peak_rss_mb"] = tidy(static_cast<double>(mr.peak_rss_kb) / 1024.0);
      entry["cpu_user_s"] = tidy(mr.cpu_user_s);
      entry["cpu_sys_s"] = tidy(mr.cpu_sys_s);
    }
    modules.push_back(std::move(entry));
  }
  s["modules"] = std::move(modules);
  s["log"] = {{"file", in.log_file},
              {"events", in.log_events},
              {"channels", in.log_channels},
              {"complete", in.log_error.empty()}};
  // Bytes of the messages per simulated second: what a log costs to keep
  // (docs/performance.md), with the camera at its rate.
  s["log"]["bytes"] = in.log_bytes;
  if (in.sim_time_s && *in.sim_time_s > 0)
    s["log"]["bytes_per_sim_s"] = static_cast<double>(in.log_bytes) / *in.sim_time_s;
  if (!in.log_filter.is_null()) s["log"]["filter"] = in.log_filter;
  if (!in.log_error.empty()) {
    s["log"]["error"] = in.log_error;
    s["log"]["lost"] = in.log_lost;
  }
  return s;
}

}  // namespace hibre::supervisor
