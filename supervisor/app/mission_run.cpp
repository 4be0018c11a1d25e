// MissionRun's phases: start, wait until every module is up, run the
// sequencer (in lockstep: one step per tick, see LockstepGate), stop the
// robot, stop the processes, write the summary.
#include "app/mission_run.hpp"

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "run/progress.hpp"

namespace hibre::supervisor {
namespace {

namespace fs = std::filesystem;

// Routes unless the environment says no (a comparison, a tool that must
// see the run's traffic on the group itself: lcm-spy).
std::unique_ptr<rt::RouteTableOwner> make_routes(Console& console) {
  const char* env = std::getenv("HIBRE_LCM_ROUTES");
  const std::string url = rt::resolve_lcm_url("");
  if ((env && std::string(env) == "0") || !rt::parse_udpm(url)) return nullptr;
  try {
    return std::make_unique<rt::RouteTableOwner>(url);
  } catch (const std::exception& e) {
    console.line(std::string("LCM routes off: ") + e.what());
    return nullptr;
  }
}

std::vector<std::string> without(std::vector<std::string> names, const std::string& name) {
  std::vector<std::string> out;
  for (auto& n : names)
    if (n != name) out.push_back(std::move(n));
  return out;
}

}  // namespace

MissionRun::MissionRun(RunConfig config)
    : config_(std::move(config)),
      mission_(*config_.mission),
      console_(config_.show_progress, config_.tty),
      routes_(make_routes(console_)),
      bus_("", rt::RouteRank::last),
      record_bus_("", rt::RouteRank::first),
      recorder_(std::make_unique<Recorder>((fs::path(config_.out_dir) / "run.lcmlog").string(),
                                           record_bus_, config_.log_filter)),
      client_(bus_, kSupervisorName),
      link_(client_, *config_.book),
      seq_(mission_),
      liveness_(config_.dead_after_s, config_.startup_s) {
  console_.log_to((fs::path(config_.out_dir) / "supervisor.log").string());
  if (auto desired = desired_points(mission_)) meter_.set_desired_points(*desired);
  if (config_.plan.lockstep) {
    follower_.emplace(without(config_.plan.lockstep_members, kSupervisorName),
                      config_.dead_after_s);
    client_.hold_resends(true);  // resent only while it holds the clock: deliver_and_ack()
  }
  subscribe();
}

MissionRun::~MissionRun() = default;

int MissionRun::run(const std::atomic<int>& signals) {
  signals_ = &signals;
  console_.line("mission '" + mission_.name + "' (" + mission_.file + "), " +
                (config_.plan.lockstep ? "sim (lockstep)" : "wall") + " clock, world " +
                config_.world_file + "; output in " + config_.out_dir);
  try {
    if (start_modules() && wait_until_ready()) {
      start_mission();
      run_mission();
    }
  } catch (const std::exception& e) {
    // A broken invariant of the supervisor itself: still stop the robot and
    // the processes, and say what happened in the summary.
    console_.line(std::string("INTERNAL ERROR: ") + e.what());
    if (state_.end("supervisor_error", e.what(), wall_s(), sim_now_s()))
      stop_robot(state_.outcome());
  }
  console_.end_progress();
  finish_stop_requests();
  stop_processes();
  return write_summary();
}

bool MissionRun::start_modules() {
  for (const auto& m : config_.plan.modules) {
    try {
      const pid_t pid = launcher_.start(m.process);
      state_.started(m.name, pid);
      liveness_.expect(m.name, wall_s());
      std::string cmd;
      for (const auto& a : m.process.argv) cmd += (cmd.empty() ? "" : " ") + a;
      console_.line("started " + m.name + " (pid " + std::to_string(pid) + "): " + cmd);
    } catch (const launcher::LaunchError& e) {
      fail_startup(mission::outcome::module_failed, e.what());
      return false;
    }
  }
  return true;
}

bool MissionRun::wait_until_ready() {
  for (;;) {
    pump(5);
    service();
    if (state_.ended()) return false;
    if (waits_.new_signal(signals_->load())) {
      fail_startup(mission::outcome::aborted, "interrupted by a signal while starting");
      return false;
    }
    const RunState::Readiness r = RunState::readiness(
        liveness_.not_ready(), follower_.has_value(),
        follower_ ? follower_->latest() : std::nullopt,
        follower_ ? follower_->waiting_for() : std::vector<std::string>{});
    if (r.ready) return true;
    Progress p;
    p.phase = "starting";
    p.wall_s = wall_s();
    p.note = r.note;
    console_.progress(progress_line(p));
  }
}

void MissionRun::start_mission() {
  double now = wall_s();
  if (follower_) {
    // The newest tick: the clock source waits for the supervisor's
    // acknowledgement of it (the first tick, or one the others have passed).
    if (auto t = follower_->take_new()) now = state_.act_on(*t);
    tick_replies_.clear();
  }
  state_.begin(wall_s(), sim_now_s());
  if (truth_) meter_.add_truth(*truth_);
  char buf[96];
  std::snprintf(buf, sizeof buf, "every module is up after %.2f s; the mission starts", wall_s());
  console_.line(buf);
  apply(seq_.start(now));
  if (follower_) deliver_and_ack(state_.acted() ? std::optional<int64_t>(state_.acted()->tick) : std::nullopt);
}

void MissionRun::run_mission() {
  while (state_.phase() == Phase::running && !seq_.finished()) {
    if (waits_.new_signal(signals_->load())) {
      handle(mission::AbortMission{"interrupted by a signal (SIGINT or SIGTERM)"});
      break;
    }
    if (follower_) {
      pump(2);
      service();
      step_lockstep();
    } else {
      pump(5);
      service();
      act(link_.take_events(), wall_s());
    }
    show_progress();
  }
}

void MissionRun::step_lockstep() {
  if (auto t = follower_->take_new()) {
    std::vector<mission::Event> replies;
    replies.swap(tick_replies_);
    act(replies, state_.act_on(*t));
    deliver_and_ack(t->tick);
  }
  if (auto again = state_.reack(follower_->take_reack())) publish_ack(*again);
  for (const auto& m : follower_->take_late(wall_s())) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s has not acknowledged tick %lld within %.2f s: the clock waits for it",
                  m.c_str(), static_cast<long long>(follower_->latest()->tick), config_.dead_after_s);
    console_.line(buf);
  }
}

void MissionRun::act(const std::vector<mission::Event>& replies, double now) {
  for (const auto& e : replies) handle(e);
  // Under the wall clock, time has moved on while the events were handled.
  if (seq_.started() && !seq_.finished()) apply(seq_.advance(follower_ ? now : seq_now()));
  if (auto abort = state_.collision(meter_.figures())) handle(*abort);
}

// A request sent at tick T must reach its module before tick T+1 for the
// run to repeat: wait for its ACCEPTED (or answer) before acknowledging T.
void MissionRun::wait_for_delivery() {
  waits_.deliveries_sent(wall_s());
  while (waits_.await_delivery(link_.all_delivered(), wall_s())) {
    pump(1);
    service();
  }
}

// While the clock waits for this acknowledgement no tick is on its way, so
// what the client sends now (the new requests, resends and re-asks of
// running ones) is between this tick and the next in every socket.
void MissionRun::deliver_and_ack(std::optional<int64_t> tick) {
  client_.hold_resends(false);
  wait_for_delivery();
  client_.spin(0);
  client_.hold_resends(!stopping_);
  if (!tick) return;
  // The recorder (a thread of its own) at most one tick behind: the clock
  // waits for this acknowledgement, so the log keeps up (a second at most,
  // then the run goes on: a stalled recorder must not stall the run).
  const double until = wall_s() + 1.0;
  while (recorder_->recorded_tick() < *tick - 1 && !recorder_->failed() && wall_s() < until)
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  publish_ack(*tick);
}

void MissionRun::stop_robot(const std::string& outcome) {
  const auto requests = RunState::stop_requests(mission_, outcome,
                                                config_.book->service("base", "Disable") != nullptr);
  for (const auto& r : requests) {
    if (!alive(r.module)) {
      console_.line("cannot send " + r.module + "." + r.service + ": " + r.module + " is not running");
      continue;
    }
    try {
      waits_.stop_sent(link_.send_plain(r), r.module + "." + r.service);
      console_.line("stopping the robot: " + r.module + "." + r.service);
    } catch (const std::exception& e) {
      console_.line("cannot send " + r.module + "." + r.service + ": " + e.what());
    }
  }
  waits_.stop_requests_sent(wall_s());
}

void MissionRun::finish_stop_requests() {
  stopping_ = true;  // the stop must arrive: resent whatever the clock does
  client_.hold_resends(false);
  const RunWaits::Answers answers = [this](int64_t id) { return answer(id); };
  while (waits_.await_stop_replies(answers, wall_s())) {
    pump(2);
    service();
    if (follower_) step_lockstep();
  }
  for (const auto& line : waits_.stop_report(answers)) console_.line(line);
}

RunWaits::Answer MissionRun::answer(int64_t request_id) const {
  const auto r = link_.reply(request_id);
  if (!r || !r->final()) return {};
  return {true, r->status == rt::Reply::Status::Done,
          std::string(rt::to_string(r->status)) + " " + r->exception + " " + r->message};
}

void MissionRun::stop_processes() {
  state_.stopping();
  for (const auto& m : config_.plan.modules) liveness_.forget(m.name);
  auto hurry = [&] {
    if (!waits_.new_signal(signals_->load())) return;
    console_.line("a second signal: killing every module now");
    for (const auto& p : launcher_.processes())
      if (p.state == launcher::ProcessState::running || p.state == launcher::ProcessState::stopping)
        ::kill(-p.pid, SIGKILL);
  };
  // The order is RunState's; here it is carried out.
  std::vector<std::string> names;
  for (const auto& p : launcher_.processes()) names.push_back(p.name);
  const auto stopping = [this](const std::string& n) {
    return launcher_.info(n).state == launcher::ProcessState::stopping;
  };
  for (const auto& stage : RunState::shutdown_order(names, kSimModule)) {
    for (const auto& n : stage.stop) launcher_.request_stop(n);
    waits_.stage_begins(stage, wall_s());
    while (waits_.await_stage(stopping, launcher_.any_active(), wall_s())) {
      pump(2);
      service();
      if (stage.keep_lockstep && follower_) step_lockstep();
      hurry();
    }
  }
  // The modules' last status posters and replies, published as they ended.
  waits_.processes_ended(wall_s());
  while (waits_.await_last_posters(wall_s())) pump(5);
  recorder_->close();
  if (recorder_->failed()) console_.line("WARNING: writing the log failed at least once (disk full?)");
}

}  // namespace hibre::supervisor
