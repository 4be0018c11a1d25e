#include "run/run_state.hpp"

#include <algorithm>
#include <cstdio>

namespace hibre::supervisor {
namespace {
constexpr double kSimStopWaitS = 6.0;  // for the sim to end its last step
}  // namespace

void RunState::started(const std::string& module, int pid) { pids_[module].push_back(pid); }

void RunState::restarted(const std::string& module, int pid) {
  pids_[module].push_back(pid);
  down_.erase(module);
}

RunState::ExitVerdict RunState::exited(const std::string& module,
                                       const std::optional<launcher::ExitStatus>& status,
                                       const std::string& log_tail) {
  down_.insert(module);
  ExitVerdict v;
  switch (phase_) {
    case Phase::starting:
      v.kind = ExitVerdict::Kind::startup_failed;
      // Exit code 2 before its first status: the module refused its input.
      v.bad_input = status && !status->signaled && status->code == 2;
      v.message = "module '" + module + "' " + (status ? status->describe() : "ended") +
                  " while starting" + log_tail;
      return v;
    case Phase::running:
      v.kind = ExitVerdict::Kind::dead;
      return v;
    case Phase::stopping:
      return v;
  }
  return v;
}

RunState::SilenceVerdict RunState::silence(const Silence& s, bool process_running) const {
  SilenceVerdict v;
  if (phase_ == Phase::stopping) return v;
  char buf[200];
  if (s.never_heard) {
    std::snprintf(buf, sizeof buf, "%s did not publish its status within %.1f s of its start",
                  s.module.c_str(), s.silent_s);
  } else {
    std::snprintf(buf, sizeof buf, "%s published no status for %.3f s: declared dead",
                  s.module.c_str(), s.silent_s);
  }
  v.message = buf;
  v.kill = process_running;
  return v;
}

std::vector<int> RunState::pids(const std::string& module) const {
  auto it = pids_.find(module);
  return it == pids_.end() ? std::vector<int>{} : it->second;
}

void RunState::begin(double wall_s, std::optional<double> sim_s) {
  phase_ = Phase::running;
  wall_start_ = wall_s;
  sim_start_ = sim_s;
  measuring_ = true;
}

bool RunState::end(const std::string& outcome, const std::string& message, double wall_s,
                   std::optional<double> sim_s) {
  if (ended()) return false;
  outcome_ = outcome;
  message_ = message;
  wall_end_ = wall_s;
  sim_end_ = sim_s;
  measuring_ = false;
  return true;
}

bool RunState::fail_startup(const std::string& outcome, const std::string& message,
                            bool bad_input) {
  if (ended()) return false;
  outcome_ = outcome;
  message_ = message;
  bad_input_ = bad_input_ || bad_input;
  phase_ = Phase::stopping;
  return true;
}

std::optional<mission::AbortMission> RunState::collision(const Figures& f) {
  if (!measuring_ || collision_reported_ || !f.first_collision_utime) return std::nullopt;
  collision_reported_ = true;
  char buf[160];
  std::snprintf(buf, sizeof buf, "the robot touched %s at t = %.3f s (simulator's truth)",
                f.first_collision_with.empty() ? "an obstacle" : f.first_collision_with.c_str(),
                static_cast<double>(*f.first_collision_utime) * 1e-6);
  return mission::AbortMission{buf, mission::outcome::collision};
}

std::vector<mission::Request> RunState::stop_requests(const mission::Mission& m,
                                                      const std::string& outcome,
                                                      bool base_can_disable) {
  std::vector<mission::Request> requests;
  if (m.stop) requests.push_back(*m.stop);
  // A mission that cannot go on also disables the base, so that nothing
  // drives it until someone enables it again.
  if (outcome != mission::outcome::reached && m.module("base") && base_can_disable)
    requests.push_back({"base", "Disable", nlohmann::json::object()});
  return requests;
}

int RunState::exit_code(bool success) const {
  if (bad_input_) return 2;
  return success ? 0 : 1;
}

RunState::Readiness RunState::readiness(const std::vector<std::string>& not_up, bool lockstep,
                                        const std::optional<Tick>& tick,
                                        const std::vector<std::string>& not_acked) {
  Readiness r;
  r.ready = not_up.empty() && (!lockstep || (tick && not_acked.empty()));
  if (r.ready) return r;
  std::string waiting;
  for (const auto& n : not_up) waiting += (waiting.empty() ? "" : ", ") + n;
  r.note = waiting.empty() ? "waiting for the first tick" : "waiting for " + waiting;
  return r;
}

double RunState::act_on(const Tick& t) {
  acted_ = t;
  return static_cast<double>(t.utime) * 1e-6;
}

std::optional<int64_t> RunState::reack(bool clock_asked) const {
  if (!clock_asked || !acted_) return std::nullopt;
  return acted_->tick;
}

double RunState::sequencer_time(bool lockstep, double wall_s) const {
  if (!lockstep) return wall_s;
  return acted_ ? static_cast<double>(acted_->utime) * 1e-6 : 0.0;
}

std::optional<double> RunState::sim_time(bool lockstep, std::optional<int64_t> truth_utime) const {
  if (lockstep) {
    if (!acted_) return std::nullopt;
    return static_cast<double>(acted_->utime) * 1e-6;
  }
  if (!truth_utime) return std::nullopt;
  return static_cast<double>(*truth_utime) * 1e-6;
}

std::vector<RunState::ShutdownStage> RunState::shutdown_order(
    const std::vector<std::string>& modules, const std::string& sim_module) {
  std::vector<ShutdownStage> stages;
  if (std::find(modules.begin(), modules.end(), sim_module) != modules.end())
    stages.push_back({{sim_module}, kSimStopWaitS, true});
  stages.push_back({modules, std::nullopt, false});
  return stages;
}

}  // namespace hibre::supervisor
