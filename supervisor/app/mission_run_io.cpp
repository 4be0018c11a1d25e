// MissionRun's inputs: the bus (status posters, ticks, acknowledgements,
// the ground truth, camera frames), the launcher's events and the liveness
// rules; and the sequencer's actions as they are carried out.
#include <poll.h>
#include <signal.h>

#include <cstring>

#include <hibre/clock_tick_t.hpp>
#include <hibre/ground_truth_t.hpp>
#include <hibre/image_t.hpp>
#include <hibre/module_status_t.hpp>
#include <hibre/tick_ack_t.hpp>

#include "app/mission_run.hpp"
#include "safe_text/safe_text.hpp"
#include "runtime/module.hpp"

namespace hibre::supervisor {
namespace {

// The simulator's channels (sim/app/sim_module.hpp).
const char* const kTruthChannel = "HIBRE_SIM/truth";
const char* const kCameraChannel = "HIBRE_HW/camera";

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

int64_t read_be64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return static_cast<int64_t>(v);
}

TruthSample to_sample(const hibre::ground_truth_t& t) {
  TruthSample s;
  s.utime = t.utime;
  s.x = t.x;
  s.y = t.y;
  s.theta = t.theta;
  s.min_clearance = t.min_clearance;
  s.collision = t.collision;
  s.collided_with = t.collided_with;
  s.n_points = t.n_points;
  for (bool in : t.points_in_view) s.n_in_view += in ? 1 : 0;
  for (const auto& uv : t.points_px) s.points_px.push_back({uv[0], uv[1]});
  return s;
}

}  // namespace

void MissionRun::subscribe() {
  for (const auto& m : config_.plan.modules) {
    const std::string name = m.name;
    bus_.subscribe(rt::status_channel(name), [this, name](const rt::Message& msg) {
      hibre::module_status_t st{};
      if (!rt::decode(msg.data, msg.size, st) || st.module != name || !launcher_.has(name)) return;
      // A status from an earlier process of the module is no sign of life.
      if (st.pid != launcher_.info(name).pid) return;
      if (!liveness_.heard(name, wall_s())) return;
      console_.line(name + " is up (pid " + std::to_string(st.pid) + ", " + st.clock + " clock)");
      if (state_.phase() == Phase::running) handle(mission::ModuleReady{name});
    });
  }
  bus_.subscribe(kTruthChannel, [this](const rt::Message& msg) {
    hibre::ground_truth_t t{};
    if (!rt::decode(msg.data, msg.size, t)) return;
    truth_ = to_sample(t);
    if (state_.measuring()) meter_.add_truth(*truth_);
  });
  bus_.subscribe(kCameraChannel, [this](const rt::Message& msg) {
    // Only the stamp is needed: read it in place rather than copy a frame.
    if (!state_.measuring() || msg.size < 16 || read_be64(msg.data) != hibre::image_t::getHash()) return;
    meter_.add_camera_frame(read_be64(msg.data + 8));
  });
  if (!follower_) return;
  bus_.subscribe(rt::kTickChannel, [this](const rt::Message& msg) {
    hibre::clock_tick_t t{};
    if (!rt::decode(msg.data, msg.size, t)) return;
    // The replies that came before the tick are those of the ticks before:
    // taken here, in the order the messages came, they are the same on
    // every run (see LockstepFollower).
    if (follower_->on_tick({t.tick, t.utime, std::set<std::string>(t.due.begin(), t.due.end())}, wall_s())) {
      for (auto& e : link_.take_events()) tick_replies_.push_back(std::move(e));
    }
    // The clock source's ticks (resent every 20 ms while it waits) are its
    // sign of life: its status poster pauses while it waits.
    if (liveness_.heard(kSimModule, wall_s()))
      console_.line(std::string(kSimModule) + " is up (ticking)");
  });
  bus_.subscribe(rt::kAckChannel, [this](const rt::Message& msg) {
    hibre::tick_ack_t a{};
    if (!rt::decode(msg.data, msg.size, a) || a.module == kSupervisorName) return;
    follower_->on_ack(a.tick, a.module);
  });
}

// Waits for a message on the bus, at most timeout_ms, then serves it and
// resends what is due (the recorder has a thread of its own).
void MissionRun::pump(int timeout_ms) {
  pollfd fds[1] = {{bus_.fileno(), POLLIN, 0}};
  ::poll(fds, 1, timeout_ms);
  client_.spin(0);
}

void MissionRun::service() {
  for (const auto& e : launcher_.poll()) on_launcher_event(e);
  // After a gap in this loop (the supervisor stopped or starved), the status
  // posters that came meanwhile are read before anyone is judged silent.
  if (liveness_.turn(wall_s())) pump(0);
  for (const auto& s : liveness_.check(wall_s())) on_silence(s);
}

void MissionRun::on_launcher_event(const launcher::Event& e) {
  using K = launcher::Event::Kind;
  switch (e.kind) {
    case K::exited: {
      if (e.expected) return;
      const bool starting = state_.phase() == Phase::starting;
      const RunState::ExitVerdict v =
          state_.exited(e.name, e.status, starting ? log_tail(e.name) : std::string());
      liveness_.forget(e.name);
      if (follower_) follower_->leave(e.name);
      link_.forget_module(e.name);
      console_.line(e.message + (e.will_restart ? "" : "; not restarted"));
      if (v.kind == RunState::ExitVerdict::Kind::startup_failed)
        fail_startup(mission::outcome::module_failed, v.message, v.bad_input);
      else if (v.kind == RunState::ExitVerdict::Kind::dead)
        handle(mission::ModuleDead{e.name, e.will_restart});
      return;
    }
    case K::restarted:
      state_.restarted(e.name, e.pid);
      liveness_.expect(e.name, wall_s());
      if (follower_) follower_->join(e.name);
      console_.line(e.message);
      return;
    case K::gave_up:
      console_.line(e.message);
      if (state_.phase() == Phase::running) handle(mission::ModuleDead{e.name, false});
      return;
    case K::killed:
    case K::restart_scheduled:
    case K::restart_failed:
      console_.line(e.message);
      return;
  }
}

void MissionRun::on_silence(const Silence& s) {
  const bool known = launcher_.has(s.module);
  const launcher::ProcessInfo p = known ? launcher_.info(s.module) : launcher::ProcessInfo{};
  const bool running = known && p.state == launcher::ProcessState::running;
  const RunState::SilenceVerdict v = state_.silence(s, running);
  if (v.message.empty()) return;
  if (v.kill) {
    ::kill(-p.pid, SIGKILL);
    console_.line(v.message + "; SIGKILL sent to pid " + std::to_string(p.pid));
    return;
  }
  console_.line(v.message);
}

void MissionRun::handle(const mission::Event& e) {
  if (!seq_.started() || seq_.finished()) return;
  apply(seq_.handle(seq_now(), e));
}

void MissionRun::apply(const std::vector<mission::Action>& actions) {
  for (const auto& action : actions) {
    std::visit(
        overloaded{
            [&](const mission::SendRequest& r) {
              try {
                link_.send(r);
              } catch (const std::exception& ex) {
                // InterfaceBook::check() has ruled this out; say so if not.
                console_.line("task " + r.task + ": cannot encode its request: " + ex.what());
                return;
              }
              console_.line("task " + r.task + ": " + r.request.module + "." + r.request.service +
                            " " + safe_text::dump_json(r.request.args) +
                            (r.attempt > 1 ? " (attempt " + std::to_string(r.attempt) + ")" : ""));
            },
            [&](const mission::AbortRequest& a) {
              link_.abort(a);
              console_.line("task " + a.task + ": aborting its request: " + a.reason);
            },
            [&](const mission::StopRobot&) {},  // sent with Finish, once the outcome is known
            [&](const mission::Finish& f) {
              if (!state_.end(f.outcome, f.message, wall_s(), sim_now_s())) return;
              console_.end_progress();
              console_.line("mission ended: " + f.outcome + " (" + f.message + ")");
              stop_robot(f.outcome);
            },
        },
        action);
  }
  task_clock_.observe(seq_.records(), sim_now_s());
}

void MissionRun::publish_ack(int64_t tick) {
  hibre::tick_ack_t ack{};
  ack.tick = tick;
  ack.module = kSupervisorName;
  // The supervisor needs no tick of its own: it acts on those the modules
  // need, and on the next step when it has just sent requests (their replies
  // are then acted on one step later, as when every step was a tick).
  const int64_t sent_mark = client_.next_request_id();
  ack.next_utime = sent_mark != acked_request_mark_ && state_.acted() ? state_.acted()->utime + 1 : -1;
  acked_request_mark_ = sent_mark;
  bus_.publish(rt::kAckChannel, ack);
}

bool MissionRun::alive(const std::string& module) const {
  return !state_.down(module) && launcher_.has(module) &&
         launcher_.info(module).state == launcher::ProcessState::running;
}

double MissionRun::wall_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

double MissionRun::seq_now() const { return state_.sequencer_time(follower_.has_value(), wall_s()); }

std::optional<double> MissionRun::sim_now_s() const {
  return state_.sim_time(follower_.has_value(),
                         truth_ ? std::optional<int64_t>(truth_->utime) : std::nullopt);
}

void MissionRun::fail_startup(const std::string& outcome, const std::string& message,
                              bool bad_input) {
  if (!state_.fail_startup(outcome, message, bad_input)) return;
  console_.end_progress();
  console_.line("the mission cannot start: " + message);
}

}  // namespace hibre::supervisor
