#include "runtime/module.hpp"
#include "safe_text/safe_text.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <exception>

#include <spdlog/spdlog.h>

#include <hibre/clock_tick_t.hpp>
#include <hibre/reply_header_t.hpp>
#include <hibre/tick_ack_t.hpp>

namespace hibre::rt {

namespace {
std::atomic<bool> g_signalled{false};
extern "C" void hibre_module_on_signal(int) { g_signalled = true; }
constexpr size_t kRepliesKept = 4096;
constexpr int64_t kStatusMinIntervalUs = 100000;  // status at most 10 Hz of module time
constexpr int64_t kStatusWallIntervalUs = 200000; // and at least 5 Hz of wall time (liveness)
using Reply = hibre::reply_header_t;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::string request_channel(const std::string& module) { return "HIBRE/" + module + "/request"; }
std::string reply_channel(const std::string& module) { return "HIBRE/" + module + "/reply"; }
std::string status_channel(const std::string& module) { return "HIBRE/" + module + "/status"; }

void Module::install_signal_handlers() {
  std::signal(SIGINT, hibre_module_on_signal);
  std::signal(SIGTERM, hibre_module_on_signal);
}

bool Module::stop_signalled() { return g_signalled; }

Module::Module(ModuleSpec& spec, Bus& bus, ModuleOptions options)
    : spec_(spec),
      bus_(bus),
      options_(std::move(options)),
      name_(options_.name.empty() ? spec.name() : options_.name),
      ctx_(name_, spec.params()),
      status_poster_(std::make_shared<SenderPort>()) {
  spec_.check();
  ctx_.set_period(spec_.period_s());
  ctx_.set_state(spec_.typed_state());
  status_.module = name_;
  status_.pid = static_cast<int32_t>(::getpid());
  status_.clock = options_.clock == ClockMode::Wall ? "wall" : "sim";
  status_.period_s = spec_.period_s();

  bus_.subscribe(request_channel(name_), [this](const Message& m) { on_request(m); });
  // Binds the spec's ports (the handles its codels hold) to this module. The
  // handles reach one module: a spec runs in one Module at a time.
  for (const auto& p : spec_.posters())
    if (p.port->bus) {
      spdlog::critical("module '{}': its spec already runs in another Module (make one spec per module)", name_);
      std::abort();
    }
  auto bind = [&](SenderPort& p, std::string channel) {
    p.bus = &bus_;
    p.ctx = &ctx_;
    p.channel = std::move(channel);
    p.sequence = 0;
  };
  bind(*status_poster_.port(), status_channel(name_));
  for (const auto& p : spec_.posters()) bind(*p.port, "HIBRE/" + name_ + "/" + p.name);
  for (const auto& out : spec_.outputs()) {
    auto it = options_.remap.find(out.name);
    bind(*out.port, it != options_.remap.end() ? it->second : out.default_channel);
  }
  for (const auto& in : spec_.inputs()) {
    auto it = options_.remap.find(in.name);
    const std::string channel = it != options_.remap.end() ? it->second : in.default_channel;
    in.port->clear();
    InputPortBase* port = in.port.get();
    const bool triggers = in.triggers;
    bus_.subscribe(channel, [this, port, triggers](const Message& m) { on_input(*port, triggers, m); });
  }
  if (options_.clock == ClockMode::Sim) {
    bus_.subscribe(kTickChannel, [this](const Message& m) { on_tick(m); });
  }
}

Module::~Module() {
  // The ports outlive the module (the spec and its handles hold them).
  for (const auto& p : spec_.posters()) p.port->bus = nullptr;
  for (const auto& o : spec_.outputs()) o.port->bus = nullptr;
  status_poster_.port()->bus = nullptr;
}

void Module::sync_parameters() {
  const uint64_t v = spec_.params().version();
  if (v == params_version_seen_) return;
  params_version_seen_ = v;
  if (!spec_.on_parameters_codel()) return;
  try {
    spec_.on_parameters_codel()(ctx_);
  } catch (const std::exception& e) {
    spdlog::error("{}: on_parameters codel threw: {}", name_, e.what());
  }
}

void Module::run() {
  publish_status();
  while (!stop_ && !g_signalled) spin_once(50);
  shutdown(g_signalled ? "module stopped by a signal" : "module stopped");
}

void Module::spin_once(int timeout_ms) {
  if (options_.clock == ClockMode::Sim) {
    bus_.handle(timeout_ms);
    if (options_.monotonic_clock() - last_status_mono_ > kStatusWallIntervalUs) publish_status();
    return;
  }
  // Periods are scheduled on the monotonic clock; the task's time (stamps in
  // posters) is the wall clock, which they document.
  const int64_t now = options_.monotonic_clock();
  if (next_period_mono_ < 0) next_period_mono_ = now;
  if (now >= next_period_mono_ || triggered_) wall_step(now, now < next_period_mono_);
  const int64_t wait_us = next_period_mono_ - options_.monotonic_clock();
  const int wait_ms = static_cast<int>(std::max<int64_t>(0, wait_us) / 1000);
  bus_.handle(std::min(timeout_ms, wait_ms));
  // A trigger that came during handle() runs the task at once, after the
  // dispatch (so with the latest of a burst, and never inside a handler).
  if (triggered_) {
    const int64_t after = options_.monotonic_clock();
    wall_step(after, after < next_period_mono_);
  }
}

void Module::wall_step(int64_t now_mono, bool triggered) {
  // Cleared before the step: a message that comes while it runs (it cannot:
  // handlers run in bus_.handle(), never inside a step) would trigger the next.
  triggered_ = false;
  // Rounded, not truncated: 0.1 s * 1e6 is 99999.99... in doubles.
  const auto period_us = static_cast<int64_t>(std::llround(spec_.period_s() * 1e6));
  // The codels' step length: the time since the last step, at most a period.
  const int64_t since = last_step_mono_ < 0 ? period_us : now_mono - last_step_mono_;
  ctx_.set_step(std::min(spec_.period_s(), static_cast<double>(std::max<int64_t>(since, 0)) * 1e-6));
  last_step_mono_ = now_mono;
  run_period(options_.wall_clock());
  if (triggered) {
    // A triggered step starts a new period: the period bounds the time
    // between two steps (a watchdog still runs when the trigger stops).
    next_period_mono_ = now_mono + period_us;
    return;
  }
  next_period_mono_ += period_us;
  // Fell behind by more than a period: skip the missed ones (counted as overruns).
  if (next_period_mono_ <= options_.monotonic_clock()) next_period_mono_ = options_.monotonic_clock() + period_us;
}

void Module::on_input(InputPortBase& port, bool triggers, const Message& m) {
  // Lockstep: pending until a tick promotes it (promote_inputs); a trigger
  // changes nothing there (the step runs on its period's ticks).
  const bool sim = options_.clock == ClockMode::Sim;
  if (!port.receive(m.data, m.size, sim, ctx_.now_utime()))
    ++status_.undecodable;  // a message of the wrong type on an input channel
  else if (triggers && !sim)
    triggered_ = true;  // the step runs once this dispatch is over (spin_once), never inside it
}

// In lockstep, the task of tick T sees exactly the inputs stamped before T:
// those were all published before the acks of earlier ticks, hence received
// before tick T, whatever the order the modules got tick T in. An input
// stamped T (a peer's output of this very tick) waits for the next tick. So
// runs are repeatable, at the price of one tick of latency per hop.
void Module::promote_inputs(int64_t tick_utime) {
  for (const auto& in : spec_.inputs()) in.port->promote(tick_utime);
}

void Module::on_tick(const Message& m) {
  hibre::clock_tick_t tick{};
  if (!decode(m.data, m.size, tick)) {
    ++status_.undecodable;
    return;
  }
  // Every tick moves time and inputs on; only a member the tick names
  // steps and acknowledges (its last acknowledgement asked for this time, or
  // the clock source needs every member: LockstepClock::due_at).
  const bool due = std::find(tick.due.begin(), tick.due.end(), name_) != tick.due.end();
  if (tick.tick > last_tick_) {
    last_tick_ = tick.tick;
    promote_inputs(tick.utime);
    if (due && (next_period_utime_ < 0 || tick.utime >= next_period_utime_)) {
      run_period(tick.utime);
      const auto period_us = static_cast<int64_t>(spec_.period_s() * 1e6 + 0.5);
      if (next_period_utime_ < 0) next_period_utime_ = tick.utime;
      while (next_period_utime_ <= tick.utime) next_period_utime_ += period_us;
    } else {
      ctx_.set_time(tick.utime);
    }
  }
  if (!due) return;
  // A tick seen again (the source resends until all acknowledge): ack again,
  // without running the task twice.
  hibre::tick_ack_t ack{};
  ack.tick = tick.tick;
  ack.module = name_;
  ack.next_utime = replied_since_ack_ ? tick.utime + 1 : next_period_utime_;
  replied_since_ack_ = false;
  bus_.publish(kAckChannel, ack);
}

void Module::run_period(int64_t utime) {
  const auto t0 = std::chrono::steady_clock::now();
  ctx_.set_time(utime);
  sync_parameters();
  try {
    if (spec_.every_period_codel()) spec_.every_period_codel()(ctx_);
  } catch (const std::exception& e) {
    spdlog::error("{}: every-period codel threw: {}", name_, e.what());
  }
  for (size_t i = 0; i < running_.size();) {
    Running& r = running_[i];
    Step s;
    try {
      s = r.activity->step(ctx_);
    } catch (const std::exception& e) {
      s = Step::Fail(exc::kInternal, std::string("activity threw: ") + e.what());
    }
    ++r.steps;
    if (s.kind == Step::Kind::Continue) {
      ++i;
      continue;
    }
    if (s.kind == Step::Kind::Done) {
      reply(r.client, r.request_id, r.service->name, Reply::DONE, "", "",
            r.activity->encoded_output());
    } else {
      r.activity->stop(ctx_);
      reply(r.client, r.request_id, r.service->name, Reply::ERROR, s.error.exception,
            s.error.message);
    }
    running_.erase(running_.begin() + static_cast<long>(i));
  }
  const double dt = seconds_since(t0);
  ++status_.cycles;
  status_.last_duration_s = dt;
  if (dt > status_.max_duration_s) status_.max_duration_s = dt;
  if (dt > spec_.period_s()) ++status_.overruns;
  if (utime - last_status_utime_ >= kStatusMinIntervalUs || utime < last_status_utime_)
    publish_status();
}

void Module::on_request(const Message& m) {
  hibre::request_t req{};
  if (!decode(m.data, m.size, req)) {
    // Nobody to reply to: count it, so that `hibre status` shows it.
    ++status_.undecodable;
    return;
  }
  ++status_.requests;
  const auto key = std::make_pair(req.header.client, req.header.request_id);
  if (auto it = replies_.find(key); it != replies_.end()) {
    ++status_.duplicates;
    bus_.publish(reply_channel(name_), it->second.data(), it->second.size());
    return;
  }
  handle_builtin_or_service(req);
}

void Module::start_activity(const hibre::request_t& req, const ServiceSpec& svc) {
  const std::string& client = req.header.client;
  const int64_t id = req.header.request_id;
  auto act = svc.make_activity();
  if (!act->decode_input(req.payload.data(), req.payload.size())) {
    reply(client, id, svc.name, Reply::ERROR, exc::kBadPayload,
          "payload is not a valid " + svc.input_type + " message");
    return;
  }
  Outcome o;
  sync_parameters();
  try {
    o = act->start_erased(ctx_);
  } catch (const std::exception& e) {
    o = Outcome::Error(exc::kInternal, std::string("start threw: ") + e.what());
  }
  if (!o.ok) {
    reply(client, id, svc.name, Reply::ERROR, o.exception, o.message);
    return;
  }
  // A service interrupts its own running instance and those it declares.
  for (size_t i = 0; i < running_.size();) {
    const auto& victims = svc.interrupt_list;
    const bool hit = running_[i].service->name == svc.name ||
                     std::find(victims.begin(), victims.end(), running_[i].service->name) !=
                         victims.end();
    if (hit) {
      interrupt(running_[i], "interrupted by " + svc.name + " from " + client);
      running_.erase(running_.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  reply(client, id, svc.name, Reply::ACCEPTED);
  running_.push_back({&svc, std::move(act), client, id, 0});
}

void Module::interrupt(Running& r, const std::string& why) {
  try {
    r.activity->stop(ctx_);
  } catch (const std::exception& e) {
    spdlog::error("{}: stop of {} threw: {}", name_, r.service->name, e.what());
  }
  reply(r.client, r.request_id, r.service->name, Reply::INTERRUPTED, "", why);
}

void Module::shutdown(const std::string& why) {
  for (auto& r : running_) interrupt(r, why);
  running_.clear();
  publish_status();
}

void Module::reply(const std::string& client, int64_t id, const std::string& service,
                   int8_t status, const std::string& exception, const std::string& message,
                   std::vector<uint8_t> payload) {
  replied_since_ack_ = true;
  hibre::reply_t r{};
  r.header.client = client;
  r.header.request_id = id;
  r.header.status = status;
  // A message may quote what a client sent (an unknown service's name) or
  // a file: made valid UTF-8 here, so that every client can show it as JSON.
  r.header.exception = safe_text::valid_utf8(exception);
  r.header.message = safe_text::valid_utf8(message);
  r.service = service;
  r.payload_size = static_cast<int32_t>(payload.size());
  r.payload = std::move(payload);
  if (status == Reply::ERROR) ++status_.errors;
  std::vector<uint8_t> bytes = encode(r);
  bus_.publish(reply_channel(name_), bytes.data(), bytes.size());
  const auto key = std::make_pair(client, id);
  if (replies_.find(key) == replies_.end()) {
    reply_order_.push_back(key);
    if (reply_order_.size() > kRepliesKept) {
      replies_.erase(reply_order_.front());
      reply_order_.pop_front();
    }
  }
  replies_[key] = std::move(bytes);
}

void Module::publish_status() {
  refresh_activities();
  last_status_utime_ = ctx_.now_utime();
  last_status_mono_ = options_.monotonic_clock();
  status_poster_.publish(status_);
}

void Module::refresh_activities() {
  status_.activities.clear();
  for (const auto& r : running_) {
    hibre::activity_status_t a{};
    a.service = r.service->name;
    a.client = r.client;
    a.request_id = r.request_id;
    a.state = r.activity->state();
    a.steps = r.steps;
    status_.activities.push_back(std::move(a));
  }
  status_.n_activities = static_cast<int16_t>(status_.activities.size());
}

}  // namespace hibre::rt
