#pragma once
// One run of a mission, the LCM side of the supervisor: starts the modules
// with the launcher, watches their status posters (Liveness), takes part in
// the lockstep (LockstepFollower), runs the Sequencer over LCM requests
// (RequestLink), measures the figures from the ground truth (FigureMeter),
// records every channel (Recorder), stops the robot and the processes at the
// end, and writes summary.json. The decisions are in the pure libraries
// (supervisor/mission, supervisor/run); this class wires them to the bus,
// the processes and the clock.
//
// Single-threaded: one loop pumps the bus, polls the launcher and acts.
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/console.hpp"
#include "app/recorder.hpp"
#include "app/request_link.hpp"
#include "runtime/bus.hpp"
#include "runtime/client.hpp"
#include "launcher/launcher.hpp"
#include "mission/sequencer.hpp"
#include "run/figures.hpp"
#include "run/interface_book.hpp"
#include "run/liveness.hpp"
#include "run/log_filter.hpp"
#include "run/lockstep_follower.hpp"
#include "run/run_plan.hpp"
#include "run/run_state.hpp"
#include "run/run_waits.hpp"
#include "run/summary.hpp"

namespace hibre::supervisor {

struct RunConfig {
  const mission::Mission* mission = nullptr;
  RunPlan plan;
  const InterfaceBook* book = nullptr;
  std::string out_dir;
  std::string world_file;
  double dead_after_s = 0.5;  // silence that makes a module dead
  double startup_s = 15.0;    // time for a module to publish its first status
  bool show_progress = true;
  bool tty = false;
  LogFilterSpec log_filter;   // channels left out of the log or decimated
};

// Exit codes of `hibre run`.
enum RunExit : int { kSuccess = 0, kFailure = 1, kBadInput = 2 };

class MissionRun {
 public:
  using Clock = std::chrono::steady_clock;

  explicit MissionRun(RunConfig config);
  ~MissionRun();
  MissionRun(const MissionRun&) = delete;
  MissionRun& operator=(const MissionRun&) = delete;

  // Runs the mission to its end and writes summary.json; returns a RunExit.
  // `signals` counts SIGINT/SIGTERM: the first aborts the mission (outcome
  // aborted, the robot stopped, the log closed), the second hurries the
  // shutdown (SIGKILL instead of waiting).
  int run(const std::atomic<int>& signals);

 private:
  // mission_run.cpp: the phases
  bool start_modules();
  bool wait_until_ready();
  void start_mission();
  void run_mission();
  void step_lockstep();
  void act(const std::vector<mission::Event>& replies, double now);
  void wait_for_delivery();
  void deliver_and_ack(std::optional<int64_t> tick);
  void stop_robot(const std::string& outcome);
  void finish_stop_requests();
  void stop_processes();
  int write_summary();

  // mission_run_io.cpp: the bus, the launcher, liveness
  void subscribe();
  void pump(int timeout_ms);
  void service();
  void on_launcher_event(const launcher::Event& e);
  void on_silence(const Silence& s);
  void handle(const mission::Event& e);
  void apply(const std::vector<mission::Action>& actions);
  void publish_ack(int64_t tick);
  bool alive(const std::string& module) const;
  double wall_s() const;
  double seq_now() const;
  std::optional<double> sim_now_s() const;
  void show_progress();
  void fail_startup(const std::string& outcome, const std::string& message, bool bad_input = false);
  RunWaits::Answer answer(int64_t request_id) const;
  std::string log_tail(const std::string& module) const;

  RunConfig config_;
  const mission::Mission& mission_;
  Console console_;
  // The run's LCM route table (runtime/bus_routes.hpp), made before the bus
  // and the modules so that every process of the run routes; none with
  // $HIBRE_LCM_ROUTES=0 or a URL that is not udpm.
  std::unique_ptr<rt::RouteTableOwner> routes_;
  // The sequencer's bus, served last by every publish: a request it sends
  // on tick T is behind tick T in every module's socket. The recorder's,
  // served first: every reaction to a message is after it in the log.
  rt::Bus bus_;
  rt::Bus record_bus_;
  std::unique_ptr<Recorder> recorder_;
  rt::Client client_;
  int64_t acked_request_mark_ = -1;  // client_.next_request_id() at the last tick ack
  bool stopping_ = false;            // the stop requests are out: resends at any time
  RequestLink link_;
  launcher::Launcher launcher_;
  mission::Sequencer seq_;
  Liveness liveness_;
  std::optional<LockstepFollower> follower_;
  std::vector<mission::Event> tick_replies_;  // the replies that came before the newest tick
  FigureMeter meter_;
  TaskClock task_clock_;
  const std::atomic<int>* signals_ = nullptr;

  using Phase = RunState::Phase;
  RunState state_;  // what happened, what to do next (the decisions)
  RunWaits waits_;  // how long each wait of the loop lasts (the decisions)
  Clock::time_point start_ = Clock::now();
  std::optional<TruthSample> truth_;  // the latest ground truth
};

}  // namespace hibre::supervisor
