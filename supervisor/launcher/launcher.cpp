#include "launcher/launcher.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "launcher/spawn.hpp"

namespace hibre::launcher {
namespace {

std::string seconds_text(std::chrono::milliseconds d) {
  std::ostringstream out;
  out << static_cast<double>(d.count()) / 1000.0 << " s";
  return out.str();
}

std::string join(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

void sleep_briefly() {
  const timespec ts{0, 2'000'000};  // 2 ms: stop() latency vs. CPU use while waiting
  nanosleep(&ts, nullptr);
}

bool active(ProcessState s) {
  return s == ProcessState::running || s == ProcessState::stopping ||
         s == ProcessState::waiting_to_restart;
}

bool alive(ProcessState s) { return s == ProcessState::running || s == ProcessState::stopping; }

}  // namespace

const char* to_string(ProcessState state) {
  switch (state) {
    case ProcessState::running:
      return "running";
    case ProcessState::stopping:
      return "stopping";
    case ProcessState::waiting_to_restart:
      return "waiting_to_restart";
    case ProcessState::stopped:
      return "stopped";
    case ProcessState::exited:
      return "exited";
    case ProcessState::failed:
      return "failed";
  }
  return "?";
}

const char* to_string(Event::Kind kind) {
  switch (kind) {
    case Event::Kind::exited:
      return "exited";
    case Event::Kind::killed:
      return "killed";
    case Event::Kind::restart_scheduled:
      return "restart_scheduled";
    case Event::Kind::restarted:
      return "restarted";
    case Event::Kind::restart_failed:
      return "restart_failed";
    case Event::Kind::gave_up:
      return "gave_up";
  }
  return "?";
}

Launcher::Launcher() = default;

Launcher::~Launcher() {
  try {
    stop_all();
  } catch (...) {
    // Nothing can be reported from a destructor; the guard still kills the
    // groups when it is destroyed right after.
  }
}

pid_t Launcher::start(const ProcessSpec& spec) {
  if (spec.name.empty()) throw LaunchError("cannot start a process without a name");
  if (auto it = children_.find(spec.name); it != children_.end() && active(it->second.state))
    throw LaunchError("cannot start '" + spec.name + "': a process of that name is " +
                      to_string(it->second.state) + " (pid " + std::to_string(it->second.pid) +
                      ")");
  try {
    spec.restart.validate();
  } catch (const LaunchError& e) {
    throw LaunchError("cannot start '" + spec.name + "': " + e.what());
  }
  if (spec.stop_grace.count() < 0)
    throw LaunchError("cannot start '" + spec.name + "': stop_grace must be >= 0 ms");

  Child c;
  c.spec = spec;
  c.executable = resolve_executable(spec);
  launch(c);
  const pid_t pid = c.pid;
  children_[spec.name] = std::move(c);
  return pid;
}

pid_t Launcher::launch(Child& c) {
  annotate(c, "# hibre-launcher: starting " + c.spec.name + " (restart " +
                  std::to_string(c.restarts) + "): " + c.executable + " " +
                  join({c.spec.argv.begin() + 1, c.spec.argv.end()}));
  pid_t forked = -1;
  try {
    c.pid = spawn(c.spec, c.executable, [this, &forked](pid_t pid) {
      forked = pid;
      guard_.watch(pid);
    });
  } catch (const LaunchError&) {
    if (forked > 0) guard_.forget(forked);  // reaped by spawn(): its id may be reused
    throw;
  }
  c.state = ProcessState::running;
  c.kill_sent = false;
  return c.pid;
}

void Launcher::request_stop(const std::string& name, Clock::time_point now) {
  Child& c = child(name);
  if (c.state == ProcessState::waiting_to_restart) {
    c.state = ProcessState::stopped;
    return;
  }
  if (c.state != ProcessState::running) return;
  // The leader is not reaped before poll() sees it exit, so the group id is
  // still ours even if the leader has just died.
  kill(-c.pid, SIGTERM);
  c.state = ProcessState::stopping;
  c.kill_at = now + c.spec.stop_grace;
}

void Launcher::stop(const std::string& name) {
  request_stop(name);
  Child& c = child(name);
  while (alive(c.state)) {
    reap(c, Clock::now());
    if (alive(c.state)) sleep_briefly();
  }
}

void Launcher::stop_all() {
  const Clock::time_point now = Clock::now();
  for (auto& [name, c] : children_) request_stop(name, now);
  for (;;) {
    bool any_alive = false;
    for (auto& [name, c] : children_) {
      reap(c, Clock::now());
      any_alive = any_alive || alive(c.state);
    }
    if (!any_alive) return;
    sleep_briefly();
  }
}

std::vector<Event> Launcher::poll(Clock::time_point now) {
  for (auto& [name, c] : children_) {
    if (alive(c.state)) reap(c, now);
    if (c.state == ProcessState::waiting_to_restart && now >= c.restart_at) try_restart(c, now);
  }
  return std::exchange(events_, {});
}

void Launcher::reap(Child& c, Clock::time_point now) {
  if (!alive(c.state)) return;
  // Look without reaping first: while the leader is a zombie its pid cannot
  // be reused, so SIGKILLing the rest of its group cannot hit a stranger.
  siginfo_t info{};
  if (waitid(P_PID, static_cast<id_t>(c.pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
    if (errno == EINTR) return;
    // ECHILD: someone else reaped it (a waitpid(-1) elsewhere). Nothing is
    // known of how it ended; report it as an exit with code -1.
    on_exit(c, ExitStatus::exited(-1), now);
    return;
  }
  if (info.si_pid == 0) {  // still running
    if (c.state == ProcessState::stopping && !c.kill_sent && now >= c.kill_at) {
      kill(-c.pid, SIGKILL);
      c.kill_sent = true;
      emit({Event::Kind::killed, c.spec.name, c.pid, std::nullopt, false, false,
            std::chrono::milliseconds(0),
            c.spec.name + " (pid " + std::to_string(c.pid) + ") still running " +
                seconds_text(c.spec.stop_grace) + " after SIGTERM: SIGKILL sent"});
    }
    return;
  }
  kill(-c.pid, SIGKILL);  // what the child left in its group dies with it
  int wait_status = 0;
  rusage usage{};  // its peak resident size, for summary.json
  while (wait4(c.pid, &wait_status, 0, &usage) < 0 && errno == EINTR) {
  }
  c.peak_rss_kb = std::max(c.peak_rss_kb, static_cast<long>(usage.ru_maxrss));
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  c.cpu_user_s += seconds(usage.ru_utime);
  c.cpu_sys_s += seconds(usage.ru_stime);
  on_exit(c, ExitStatus::from_wait_status(wait_status), now);
}

void Launcher::on_exit(Child& c, const ExitStatus& status, Clock::time_point now) {
  guard_.forget(c.pid);
  c.last_exit = status;
  const std::string who = c.spec.name + " (pid " + std::to_string(c.pid) + ") ";
  annotate(c, "# hibre-launcher: " + who + status.describe());

  Event e{Event::Kind::exited,
          c.spec.name,
          c.pid,
          status,
          false,
          false,
          std::chrono::milliseconds(0),
          who + status.describe()};
  if (c.state == ProcessState::stopping) {
    c.state = ProcessState::stopped;
    e.expected = true;
    e.message += " (stopped)";
    emit(std::move(e));
    return;
  }
  const RestartPolicy& policy = c.spec.restart;
  if (!policy.wants_restart(status)) {
    c.state = ProcessState::exited;
    emit(std::move(e));
    return;
  }
  e.will_restart = c.restarts < policy.max_restarts;
  emit(std::move(e));
  schedule_or_give_up(c, now, status.describe());
}

void Launcher::schedule_or_give_up(Child& c, Clock::time_point now, std::string why) {
  const RestartPolicy& policy = c.spec.restart;
  if (c.restarts >= policy.max_restarts) {
    c.state = ProcessState::failed;
    emit({Event::Kind::gave_up, c.spec.name, c.pid, c.last_exit, false, false,
          std::chrono::milliseconds(0),
          c.spec.name + ": " + why + "; no restart left (max_restarts " +
              std::to_string(policy.max_restarts) + ")"});
    return;
  }
  const std::chrono::milliseconds delay = policy.delay_before(c.restarts);
  c.state = ProcessState::waiting_to_restart;
  c.restart_at = now + delay;
  emit({Event::Kind::restart_scheduled, c.spec.name, c.pid, std::nullopt, false, false, delay,
        c.spec.name + ": restart " + std::to_string(c.restarts + 1) + " of " +
            std::to_string(policy.max_restarts) + " in " + seconds_text(delay)});
}

void Launcher::try_restart(Child& c, Clock::time_point now) {
  ++c.restarts;
  try {
    launch(c);
  } catch (const LaunchError& e) {
    c.state = ProcessState::exited;
    emit({Event::Kind::restart_failed, c.spec.name, c.pid, std::nullopt, false, false,
          std::chrono::milliseconds(0), e.what()});
    schedule_or_give_up(c, now, "restart failed");
    return;
  }
  emit({Event::Kind::restarted, c.spec.name, c.pid, std::nullopt, false, false,
        std::chrono::milliseconds(0),
        c.spec.name + " restarted (restart " + std::to_string(c.restarts) + "), pid " +
            std::to_string(c.pid)});
}

void Launcher::annotate(const Child& c, const std::string& line) const {
  if (c.spec.output_path.empty()) return;
  std::ofstream out(c.spec.output_path, std::ios::app);
  out << line << '\n';  // best effort: spawn reports an unusable output file
}

Launcher::Child& Launcher::child(const std::string& name) {
  auto it = children_.find(name);
  if (it == children_.end()) throw LaunchError("no process named '" + name + "'");
  return it->second;
}

const Launcher::Child& Launcher::child(const std::string& name) const {
  auto it = children_.find(name);
  if (it == children_.end()) throw LaunchError("no process named '" + name + "'");
  return it->second;
}

void Launcher::emit(Event e) { events_.push_back(std::move(e)); }

ProcessInfo Launcher::info(const std::string& name) const {
  const Child& c = child(name);
  return {c.spec.name, c.state,      c.pid,          c.restarts,
          c.last_exit, c.executable, c.spec.output_path, c.peak_rss_kb,
          c.cpu_user_s, c.cpu_sys_s};
}

std::vector<ProcessInfo> Launcher::processes() const {
  std::vector<ProcessInfo> out;
  for (const auto& [name, c] : children_) out.push_back(info(name));
  return out;
}

bool Launcher::any_active() const {
  for (const auto& [name, c] : children_)
    if (active(c.state)) return true;
  return false;
}

std::optional<Launcher::Clock::time_point> Launcher::next_deadline() const {
  std::optional<Clock::time_point> next;
  auto consider = [&next](Clock::time_point t) {
    if (!next || t < *next) next = t;
  };
  for (const auto& [name, c] : children_) {
    if (c.state == ProcessState::stopping && !c.kill_sent) consider(c.kill_at);
    if (c.state == ProcessState::waiting_to_restart) consider(c.restart_at);
  }
  return next;
}

}  // namespace hibre::launcher
