#pragma once
// What a run is at each moment and what it must do next, given what the
// supervisor's I/O loop saw (processes started and ended, the mission's
// start and end, the ground truth's figures) and the times it read: the
// decisions of app/MissionRun, without LCM, processes or a clock, so that
// they are tested with made-up events (test/run_state_test.cpp).
//
// The rules: a run ends once (the first end wins: a collision after a
// Finish, or a second signal, changes nothing); a module that exits while
// starting fails the start, as bad input when it refused its parameters
// (exit code 2 before its first status); one that exits while running is
// dead for the sequencer, restarted or not; one that exits while stopping
// was asked to. The robot is stopped with the mission's stop request, and
// Disabled too when the mission did not reach its goal. The mission starts
// once every module is up and, in lockstep, every member has acknowledged
// the newest tick; each tick is acted on once, at its simulated time, and
// acknowledged again whenever the clock resends it; the processes end the
// sim first (see shutdown_order()).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "launcher/exit_status.hpp"
#include "mission/mission.hpp"
#include "mission/sequencer.hpp"
#include "run/figures.hpp"
#include "run/liveness.hpp"
#include "run/lockstep_follower.hpp"

namespace hibre::supervisor {

class RunState {
 public:
  enum class Phase { starting, running, stopping };

  // What a process's unexpected end means.
  struct ExitVerdict {
    enum class Kind { startup_failed, dead, nothing } kind = Kind::nothing;
    std::string message;     // for startup_failed: why the mission cannot start
    bool bad_input = false;  // startup_failed because it refused its parameters
  };

  Phase phase() const { return phase_; }

  // Processes (pids in the order they ran, restarts included).
  void started(const std::string& module, int pid);
  void restarted(const std::string& module, int pid);
  // An end the launcher did not expect. `log_tail` is quoted in the message.
  ExitVerdict exited(const std::string& module, const std::optional<launcher::ExitStatus>& status,
                     const std::string& log_tail);
  // A module gone silent (Liveness): what to say, and whether to SIGKILL
  // it. A process that still runs is hung: killed, so that the launcher
  // reports its end and applies its restart policy as for any death. While
  // stopping, silences are expected and mean nothing (empty message).
  struct SilenceVerdict {
    std::string message;
    bool kill = false;
  };
  SilenceVerdict silence(const Silence& s, bool process_running) const;

  bool down(const std::string& module) const { return down_.count(module) != 0; }
  const std::set<std::string>& down_modules() const { return down_; }
  std::vector<int> pids(const std::string& module) const;

  // The mission's span.
  void begin(double wall_s, std::optional<double> sim_s);
  bool measuring() const { return measuring_; }
  // Ends the mission (outcome, why) at these times; false when it had ended
  // already (then nothing changes and nothing more is to be done).
  bool end(const std::string& outcome, const std::string& message, double wall_s,
           std::optional<double> sim_s);
  // The mission cannot start; false when it had already ended.
  bool fail_startup(const std::string& outcome, const std::string& message, bool bad_input);
  void stopping() { phase_ = Phase::stopping; }
  bool ended() const { return !outcome_.empty(); }

  // Whether the mission may start (wait_until_ready). `not_up`: the modules
  // with no status yet (Liveness). In lockstep, every member must also have
  // acknowledged the newest tick (`tick` known, `not_acked` empty): it has
  // seen it, so the first request reaches it after that tick, as every
  // later one does. `note` says what is awaited, for the progress line.
  struct Readiness {
    bool ready = false;
    std::string note;
  };
  static Readiness readiness(const std::vector<std::string>& not_up, bool lockstep,
                             const std::optional<Tick>& tick,
                             const std::vector<std::string>& not_acked);

  // The lockstep, tick by tick (step_lockstep). A new tick is acted on at
  // once, at its simulated time; the I/O loop then waits for the requests
  // it sent to be delivered and acknowledges it. A resent tick (the clock
  // source still waits) is acknowledged again: the last one acted on.
  // Returns the time to give the sequencer.
  double act_on(const Tick& t);
  std::optional<int64_t> reack(bool clock_asked) const;
  const std::optional<Tick>& acted() const { return acted_; }
  // The sequencer's time: simulated (the tick acted on) in lockstep, or
  // the wall time; and the simulated time, known from the tick acted on or
  // (wall clock) from the latest ground truth.
  double sequencer_time(bool lockstep, double wall_s) const;
  std::optional<double> sim_time(bool lockstep, std::optional<int64_t> truth_utime) const;

  // The order the processes end in. The sim first, while the others still
  // acknowledge its ticks (the lockstep kept going), so that it ends its
  // step at once instead of waiting for acknowledgements that will never
  // come; it has `wait_s` to end. Then every module, waited for to the
  // end (no wait_s).
  struct ShutdownStage {
    std::vector<std::string> stop;  // to ask to stop (SIGTERM)
    std::optional<double> wait_s;   // at most this long; none: until every process has ended
    bool keep_lockstep = false;     // go on acting on ticks while waiting
  };
  static std::vector<ShutdownStage> shutdown_order(const std::vector<std::string>& modules,
                                                   const std::string& sim_module);

  // The first collision in the truth, while measuring: an AbortMission for
  // the sequencer, once.
  std::optional<mission::AbortMission> collision(const Figures& f);

  // The requests that stop the robot at the end of a mission that ended
  // with `outcome`. `base_can_disable`: the base has a Disable service.
  static std::vector<mission::Request> stop_requests(const mission::Mission& m,
                                                     const std::string& outcome,
                                                     bool base_can_disable);

  // `hibre run`'s exit status (RunExit: 0, 1, 2) once the summary says
  // whether the run succeeded.
  int exit_code(bool success) const;

  const std::string& outcome() const { return outcome_; }  // empty until the end
  const std::string& message() const { return message_; }
  std::optional<double> wall_start() const { return wall_start_; }
  std::optional<double> wall_end() const { return wall_end_; }
  std::optional<double> sim_start() const { return sim_start_; }
  std::optional<double> sim_end() const { return sim_end_; }

 private:
  Phase phase_ = Phase::starting;
  std::string outcome_, message_;
  bool bad_input_ = false;
  bool measuring_ = false;
  bool collision_reported_ = false;
  std::optional<double> wall_start_, wall_end_, sim_start_, sim_end_;
  std::optional<Tick> acted_;  // the last tick acted on (lockstep)
  std::set<std::string> down_;
  std::map<std::string, std::vector<int>> pids_;
};

}  // namespace hibre::supervisor
