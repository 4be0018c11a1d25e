#pragma once
// The mission's sequence evaluator: a state machine over the task list, with
// events in and actions out. Pure: no LCM, no threads, no clock (`now` is an
// input, in seconds of whatever clock the mission runs on: sim time in
// lockstep, wall time otherwise), so that it is tested on its own and a run
// can be replayed from its log of events.
//
// The supervisor's loop turns replies, status posters and the launcher's
// events into Events, calls handle(), and carries out the Actions in order
// (an AbortRequest before the SendRequest that follows it).
//
// Semantics, in short (missions/README.md has the long form):
//  - Tasks run one at a time, in order; a task is done when its request's
//    DONE reply comes. Each request gets the task's timeout_s; the whole
//    mission gets the mission's timeout_s from start().
//  - An ERROR reply's exception, `timeout` and `interrupted` go through the
//    task's exception policies: retry (a new request), skip (the next task),
//    abort (the mission ends with the exception's name as its outcome).
//  - A module that dies for good ends the mission with `module_failed`; one
//    that the launcher restarts makes the current task wait for it and then
//    resend its request (not counted as a retry; the timeout still runs).
//  - Replies that do not answer the current request are ignored and counted.
//  - Timeouts are checked first on every call: an event that comes after a
//    deadline (at a `now` past it) finds the deadline already handled.
//  - Every end emits StopRobot, then Finish; after that, events are ignored.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "mission/mission.hpp"

namespace hibre::mission {

// Mission outcomes other than an exception's name.
namespace outcome {
inline constexpr const char* reached = "reached";
inline constexpr const char* timeout = "timeout";
inline constexpr const char* module_failed = "module_failed";
inline constexpr const char* aborted = "aborted";
inline constexpr const char* collision = "collision";  // the simulator saw the robot touch an obstacle
}  // namespace outcome

// The exception names the sequencer itself gives to policies.
namespace exception_name {
inline constexpr const char* timeout = "timeout";
inline constexpr const char* interrupted = "interrupted";
}  // namespace exception_name

// ---- events (inputs) ----
struct TaskAccepted {
  int64_t request_id;
};
struct TaskDone {
  int64_t request_id;
  nlohmann::json output;
};
struct TaskError {
  int64_t request_id;
  std::string exception;
  std::string message;
};
struct TaskInterrupted {
  int64_t request_id;
  std::string message;
};
struct ModuleDead {  // its status poster stopped, or the launcher saw it exit
  std::string module;
  bool restarting = false;  // the launcher will start it again
};
struct ModuleReady {  // (re)started and publishing its status again
  std::string module;
};
struct AbortMission {  // e.g. Ctrl-C, or a collision the simulator saw
  std::string reason;
  std::string outcome = outcome::aborted;  // the mission's outcome, e.g. outcome::collision
};
struct TimePassed {};
using Event = std::variant<TaskAccepted, TaskDone, TaskError, TaskInterrupted, ModuleDead,
                           ModuleReady, AbortMission, TimePassed>;

// ---- actions (outputs) ----
struct SendRequest {
  int64_t request_id;  // unique in the run, increasing from 1
  std::string task;
  int attempt;  // 1 for the first request of the task
  Request request;
};
struct AbortRequest {
  int64_t request_id;
  std::string task;
  std::string module;
  std::string reason;
};
struct StopRobot {
  std::optional<Request> request;  // the mission's `stop`, if it has one
  std::string reason;
};
struct Finish {
  std::string outcome;
  std::string message;
};
using Action = std::variant<SendRequest, AbortRequest, StopRobot, Finish>;

struct TaskRecord {
  std::string name;
  std::string outcome = "not_run";  // done, skipped, not_run, or the mission's outcome
  std::string exception;            // the last exception met, if any
  std::string message;              // its message
  int attempts = 0;                 // requests sent
  std::optional<double> start_s;
  std::optional<double> end_s;
  nlohmann::json output;  // DONE's output
};

class Sequencer {
 public:
  // Copies what it needs. Throws std::invalid_argument on a mission the
  // parser would have refused (no tasks, a timeout <= 0, an unknown module).
  explicit Sequencer(const Mission& mission);

  std::vector<Action> start(double now);  // sends the first request
  // Throws std::invalid_argument when `now` is NaN or goes back in time, and
  // std::logic_error when called before start().
  std::vector<Action> handle(double now, const Event& event);
  std::vector<Action> advance(double now) { return handle(now, TimePassed{}); }

  bool started() const { return phase_ != Phase::idle; }
  bool finished() const { return phase_ == Phase::finished; }
  const std::string& outcome() const { return outcome_; }  // empty until finished
  const std::vector<TaskRecord>& records() const { return records_; }
  const TaskRecord* current() const;  // the task in progress, if any
  std::optional<int64_t> pending_request() const { return request_id_; }
  // The next time at which advance() would act, for a loop that sleeps.
  std::optional<double> next_deadline() const;
  int64_t ignored_replies() const { return ignored_; }

 private:
  enum class Phase { idle, sent, running, waiting_for_module, finished };

  void check_time(double now);
  void check_timeouts(double now, std::vector<Action>& out);
  void begin_task(size_t index, double now, std::vector<Action>& out);
  void send(double now, std::vector<Action>& out);
  void complete_task(double now, const std::string& how, std::vector<Action>& out);
  void apply_policy(double now, const std::string& exception, const std::string& message,
                    std::vector<Action>& out);
  void abort_pending(const std::string& reason, std::vector<Action>& out);
  void finish(double now, const std::string& outcome, const std::string& message,
              std::vector<Action>& out);
  bool matches(int64_t request_id);
  const TaskSpec& task() const { return tasks_[index_]; }

  void on(double now, const TaskAccepted& e, std::vector<Action>& out);
  void on(double now, const TaskDone& e, std::vector<Action>& out);
  void on(double now, const TaskError& e, std::vector<Action>& out);
  void on(double now, const TaskInterrupted& e, std::vector<Action>& out);
  void on(double now, const ModuleDead& e, std::vector<Action>& out);
  void on(double now, const ModuleReady& e, std::vector<Action>& out);
  void on(double now, const AbortMission& e, std::vector<Action>& out);
  void on(double now, const TimePassed& e, std::vector<Action>& out);

  std::vector<TaskSpec> tasks_;
  PolicyTable mission_policies_;
  double timeout_s_;
  std::optional<Request> stop_;
  std::set<std::string> modules_;

  Phase phase_ = Phase::idle;
  size_t index_ = 0;
  std::optional<int64_t> request_id_;
  int64_t next_id_ = 1;
  int retries_used_ = 0;
  double mission_start_ = 0;
  double attempt_start_ = 0;
  std::optional<double> last_now_;
  std::set<std::string> down_;  // modules the launcher is restarting
  std::vector<TaskRecord> records_;
  std::string outcome_;
  int64_t ignored_ = 0;
};

}  // namespace hibre::mission
