#include "mission/sequencer.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hibre::mission {
namespace {

bool is_reply(const Event& e) {
  return std::holds_alternative<TaskAccepted>(e) || std::holds_alternative<TaskDone>(e) ||
         std::holds_alternative<TaskError>(e) || std::holds_alternative<TaskInterrupted>(e);
}

std::string seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

}  // namespace

Sequencer::Sequencer(const Mission& mission)
    : tasks_(mission.tasks),
      mission_policies_(mission.on_exception),
      timeout_s_(mission.timeout_s),
      stop_(mission.stop) {
  for (const auto& m : mission.modules) modules_.insert(m.name);
  if (tasks_.empty()) throw std::invalid_argument("sequencer: the mission has no task");
  if (!(timeout_s_ > 0) || !std::isfinite(timeout_s_))
    throw std::invalid_argument("sequencer: the mission's timeout_s must be > 0");
  for (const auto& t : tasks_) {
    if (!(t.timeout_s > 0) || !std::isfinite(t.timeout_s))
      throw std::invalid_argument("sequencer: task '" + t.name + "': timeout_s must be > 0");
    if (modules_.count(t.request.module) == 0)
      throw std::invalid_argument("sequencer: task '" + t.name + "': module '" + t.request.module +
                                  "' is not in the mission");
    TaskRecord r;
    r.name = t.name;
    records_.push_back(std::move(r));
  }
}

const TaskRecord* Sequencer::current() const {
  if (phase_ == Phase::idle || phase_ == Phase::finished) return nullptr;
  return &records_[index_];
}

std::optional<double> Sequencer::next_deadline() const {
  if (phase_ == Phase::idle || phase_ == Phase::finished) return std::nullopt;
  return std::min(mission_start_ + timeout_s_, attempt_start_ + task().timeout_s);
}

void Sequencer::check_time(double now) {
  if (!std::isfinite(now)) throw std::invalid_argument("sequencer: time is not a finite number");
  if (last_now_ && now < *last_now_) {
    std::ostringstream m;
    m << "sequencer: time went back from " << *last_now_ << " to " << now;
    throw std::invalid_argument(m.str());
  }
  last_now_ = now;
}

std::vector<Action> Sequencer::start(double now) {
  if (phase_ != Phase::idle) throw std::logic_error("sequencer: start() called twice");
  check_time(now);
  mission_start_ = now;
  std::vector<Action> out;
  begin_task(0, now, out);
  return out;
}

std::vector<Action> Sequencer::handle(double now, const Event& event) {
  if (phase_ == Phase::idle) throw std::logic_error("sequencer: an event before start()");
  check_time(now);
  std::vector<Action> out;
  if (phase_ == Phase::finished) {
    if (is_reply(event)) ++ignored_;
    return out;
  }
  check_timeouts(now, out);
  if (phase_ == Phase::finished) {
    if (is_reply(event)) ++ignored_;  // it came too late to count
    return out;
  }
  std::visit([&](const auto& e) { on(now, e, out); }, event);
  return out;
}

void Sequencer::check_timeouts(double now, std::vector<Action>& out) {
  if (now - mission_start_ >= timeout_s_) {
    abort_pending("the mission's timeout passed", out);
    finish(now, outcome::timeout,
           "the mission's timeout (" + seconds(timeout_s_) + ") passed during task '" +
               task().name + "'",
           out);
    return;
  }
  if (now - attempt_start_ >= task().timeout_s) {
    abort_pending("the task's timeout passed", out);
    apply_policy(now, exception_name::timeout,
                 "no reply within the task's timeout (" + seconds(task().timeout_s) + ")", out);
  }
}

void Sequencer::begin_task(size_t index, double now, std::vector<Action>& out) {
  index_ = index;
  retries_used_ = 0;
  records_[index_].start_s = now;
  send(now, out);
}

void Sequencer::send(double now, std::vector<Action>& out) {
  attempt_start_ = now;
  request_id_.reset();
  if (down_.count(task().request.module) != 0) {
    phase_ = Phase::waiting_for_module;  // sent when the module is back (ModuleReady)
    return;
  }
  const int64_t id = next_id_++;
  request_id_ = id;
  phase_ = Phase::sent;
  TaskRecord& r = records_[index_];
  ++r.attempts;
  out.push_back(SendRequest{id, task().name, r.attempts, task().request});
}

void Sequencer::complete_task(double now, const std::string& how, std::vector<Action>& out) {
  TaskRecord& r = records_[index_];
  r.outcome = how;
  r.end_s = now;
  request_id_.reset();
  if (index_ + 1 < tasks_.size()) {
    begin_task(index_ + 1, now, out);
    return;
  }
  int skipped = 0;
  for (const auto& rec : records_) skipped += rec.outcome == "skipped" ? 1 : 0;
  std::string message = "all " + std::to_string(tasks_.size()) + " tasks ended";
  if (skipped > 0) message += " (" + std::to_string(skipped) + " skipped)";
  finish(now, outcome::reached, message, out);
}

void Sequencer::apply_policy(double now, const std::string& exception, const std::string& message,
                             std::vector<Action>& out) {
  TaskRecord& r = records_[index_];
  r.exception = exception;
  r.message = message;
  request_id_.reset();
  const ExceptionPolicy p = policy_for(exception, task().on_exception, mission_policies_);
  ExceptionPolicy::Action action = p.action;
  if (action == ExceptionPolicy::Action::retry) {
    if (retries_used_ < p.retries) {
      ++retries_used_;
      send(now, out);
      return;
    }
    action = p.then;
  }
  if (action == ExceptionPolicy::Action::skip) {
    complete_task(now, "skipped", out);
    return;
  }
  std::string why = "task '" + task().name + "' (" + task().request.module + "." +
                    task().request.service + "): " + exception;
  if (!message.empty()) why += ": " + message;
  if (p.action == ExceptionPolicy::Action::retry)
    why += " (after " + std::to_string(p.retries) + " retries)";
  finish(now, exception, why, out);
}

void Sequencer::abort_pending(const std::string& reason, std::vector<Action>& out) {
  if (!request_id_ || down_.count(task().request.module) != 0) return;
  out.push_back(AbortRequest{*request_id_, task().name, task().request.module, reason});
  request_id_.reset();
}

void Sequencer::finish(double now, const std::string& how, const std::string& message,
                       std::vector<Action>& out) {
  TaskRecord& r = records_[index_];
  if (!r.end_s) {  // the task the mission ended in (not one already done or skipped)
    r.outcome = how;
    r.end_s = now;
  }
  request_id_.reset();
  phase_ = Phase::finished;
  outcome_ = how;
  out.push_back(StopRobot{stop_, message});
  out.push_back(Finish{how, message});
}

bool Sequencer::matches(int64_t request_id) {
  const bool ok = request_id_ && *request_id_ == request_id;
  if (!ok) ++ignored_;
  return ok;
}

void Sequencer::on(double, const TaskAccepted& e, std::vector<Action>&) {
  if (!matches(e.request_id)) return;
  if (phase_ == Phase::sent) phase_ = Phase::running;  // a repeated ACCEPTED changes nothing
}

void Sequencer::on(double now, const TaskDone& e, std::vector<Action>& out) {
  if (!matches(e.request_id)) return;
  records_[index_].output = e.output;
  complete_task(now, "done", out);
}

void Sequencer::on(double now, const TaskError& e, std::vector<Action>& out) {
  if (!matches(e.request_id)) return;
  apply_policy(now, e.exception.empty() ? std::string("error") : e.exception, e.message, out);
}

void Sequencer::on(double now, const TaskInterrupted& e, std::vector<Action>& out) {
  if (!matches(e.request_id)) return;
  apply_policy(now, exception_name::interrupted, e.message, out);
}

void Sequencer::on(double now, const ModuleDead& e, std::vector<Action>& out) {
  if (modules_.count(e.module) == 0) return;
  const bool current_module = task().request.module == e.module;
  if (!e.restarting) {
    // An abort can only reach a module that is alive.
    if (!current_module) abort_pending("module " + e.module + " died", out);
    down_.insert(e.module);
    finish(now, outcome::module_failed,
           "module '" + e.module + "' died during task '" + task().name + "'", out);
    return;
  }
  down_.insert(e.module);
  if (current_module && request_id_) {
    // The request died with the module: resent when the module is back.
    request_id_.reset();
    phase_ = Phase::waiting_for_module;
  }
}

void Sequencer::on(double now, const ModuleReady& e, std::vector<Action>& out) {
  if (down_.erase(e.module) == 0) return;
  if (phase_ == Phase::waiting_for_module && task().request.module == e.module) send(now, out);
}

void Sequencer::on(double now, const AbortMission& e, std::vector<Action>& out) {
  const std::string how = e.outcome.empty() ? std::string(outcome::aborted) : e.outcome;
  abort_pending("the mission was aborted: " + e.reason, out);
  finish(now, how, how + ": " + e.reason, out);
}

void Sequencer::on(double, const TimePassed&, std::vector<Action>&) {}

}  // namespace hibre::mission
