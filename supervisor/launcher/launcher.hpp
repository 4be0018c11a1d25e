#pragma once
// Starts, watches, restarts and stops the supervisor's child processes.
// No LCM, no threads: the supervisor's loop calls poll() often (every few
// milliseconds); poll() never blocks. Time is an argument of poll() so that
// back-off and grace deadlines follow whatever clock the loop uses
// (std::chrono::steady_clock in the plain overload).
//
// No child outlives the launcher's process (see spawn.hpp and
// orphan_guard.hpp): each child is the leader of its own process group and
// has PR_SET_PDEATHSIG(SIGKILL); stops signal the whole group; when a child
// ends, what is left of its group is SIGKILLed; the destructor stops
// everything; a guardian process kills the groups if the launcher's process
// dies without running its destructor.
//
// Use one Launcher per process, from one long-lived thread: the death signal
// fires when the thread that forked the child ends, not only the process.
// The launcher reaps its children by pid only (never waitpid(-1)), so other
// code may manage children of its own; but SIGCHLD must not be set to
// SIG_IGN (the kernel would reap them first, and every exit would read as
// code -1).
#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "launcher/exit_status.hpp"
#include "launcher/launch_error.hpp"
#include "launcher/orphan_guard.hpp"
#include "launcher/process_spec.hpp"

namespace hibre::launcher {

enum class ProcessState {
  running,
  stopping,            // SIGTERM sent; SIGKILL at the grace deadline
  waiting_to_restart,  // ended on its own; restarts when the back-off delay has passed
  stopped,             // ended after stop() (or its restart was cancelled by stop())
  exited,              // ended on its own and its policy does not restart it
  failed,              // its policy wanted a restart but max_restarts was reached
};
const char* to_string(ProcessState state);

struct Event {
  enum class Kind {
    exited,             // a child ended: `status`; `expected` when stop() asked for it
    killed,             // the grace time passed after SIGTERM: SIGKILL sent to the group
    restart_scheduled,  // a restart will happen after `delay`
    restarted,          // started again: the new `pid`
    restart_failed,     // a restart could not start the program: `message` says why
    gave_up,            // the policy wanted a restart but max_restarts was reached
  };
  Kind kind;
  std::string name;
  pid_t pid = -1;                      // the child the event is about
  std::optional<ExitStatus> status;    // with `exited`
  bool expected = false;               // with `exited`: the end was asked for
  bool will_restart = false;           // with `exited`: a restart is scheduled
  std::chrono::milliseconds delay{0};  // with `restart_scheduled`
  std::string message;                 // every event: one line for people and logs
};
const char* to_string(Event::Kind kind);

struct ProcessInfo {
  std::string name;
  ProcessState state = ProcessState::exited;
  pid_t pid = -1;    // current or last pid
  int restarts = 0;  // restarts attempted so far
  std::optional<ExitStatus> last_exit;
  std::string executable;  // the resolved path
  std::string output_path;
  // The largest peak resident size (VmHWM, kB) of its processes that have
  // ended, restarts included (wait4's ru_maxrss); 0 while none has.
  long peak_rss_kb = 0;
  // CPU seconds its ended processes spent, restarts included (wait4's
  // ru_utime and ru_stime): where a lockstep run's time goes, per module.
  double cpu_user_s = 0;
  double cpu_sys_s = 0;
};

class Launcher {
 public:
  using Clock = std::chrono::steady_clock;

  Launcher();   // forks the orphan guard; throws LaunchError when it cannot
  ~Launcher();  // stop_all(): SIGTERM, grace, SIGKILL; every child is reaped
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  // Starts a process; returns its pid. Throws LaunchError, with the name and
  // the path, when the executable does not exist or cannot run, the working
  // directory or output file is unusable, the policy is invalid, or a process
  // of that name is still running. A name whose process has ended may be
  // started again (it is replaced).
  pid_t start(const ProcessSpec& spec);

  // Non-blocking stop: SIGTERM to the group now, SIGKILL from poll() once the
  // spec's grace time has passed. Cancels a pending restart. No-op on a
  // process that has already ended.
  void request_stop(const std::string& name, Clock::time_point now = Clock::now());
  // Blocking stop of one process / of all, in parallel; returns when reaped
  // (at most the longest grace time plus the time SIGKILL takes).
  void stop(const std::string& name);
  void stop_all();

  // Reaps children that ended, escalates stops past their grace time, starts
  // restarts that are due. Never blocks. Returns what happened since the last
  // call (including during stop()/stop_all()), in order.
  std::vector<Event> poll(Clock::time_point now);
  std::vector<Event> poll() { return poll(Clock::now()); }

  ProcessInfo info(const std::string& name) const;  // throws LaunchError on an unknown name
  std::vector<ProcessInfo> processes() const;       // sorted by name
  bool has(const std::string& name) const { return children_.count(name) != 0; }
  // True while any process runs, is stopping or waits to restart.
  bool any_active() const;
  // The earliest time poll() has something to do besides reaping (a grace
  // deadline or a restart), for a loop that wants to sleep until then.
  std::optional<Clock::time_point> next_deadline() const;

  pid_t guardian_pid() const { return guard_.pid(); }

 private:
  struct Child {
    ProcessSpec spec;
    std::string executable;
    ProcessState state = ProcessState::exited;
    pid_t pid = -1;
    int restarts = 0;
    bool kill_sent = false;
    Clock::time_point kill_at{};
    Clock::time_point restart_at{};
    std::optional<ExitStatus> last_exit;
    long peak_rss_kb = 0;
    double cpu_user_s = 0;
    double cpu_sys_s = 0;
  };

  pid_t launch(Child& child);  // spawns; updates pid and state; throws LaunchError
  void reap(Child& child, Clock::time_point now);
  void on_exit(Child& child, const ExitStatus& status, Clock::time_point now);
  void schedule_or_give_up(Child& child, Clock::time_point now, std::string why);
  void try_restart(Child& child, Clock::time_point now);
  void annotate(const Child& child, const std::string& line) const;
  Child& child(const std::string& name);
  const Child& child(const std::string& name) const;
  void emit(Event e);

  OrphanGuard guard_;
  std::map<std::string, Child> children_;
  std::vector<Event> events_;
};

}  // namespace hibre::launcher
