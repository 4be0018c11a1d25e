#pragma once
// Which modules are alive, judged by when each was last heard: its status
// poster (every module publishes it at least every 0.2 s of wall time) or,
// for the simulator in lockstep, its ticks (resent every 20 ms while it
// waits for acknowledgements, when its status may pause). A module silent
// for longer than `dead_after_s` is declared dead, once; one that was never
// heard within `startup_s` of its start did not come up.
//
// Silence is the module's, not the supervisor's: the supervisor's loop
// calls turn() on every turn, and a gap between two turns longer than
// kMaxLoopGapS (the supervisor was stopped, SIGSTOP, or starved) is time
// when nothing could be heard; all of it beyond kMaxLoopGapS is counted as
// no one's silence. (After such a gap the loop reads the bus again before
// it calls check().)
//
// Pure: time is an input (seconds of a monotonic clock), so that the rules
// are tested without waiting.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hibre::supervisor {

struct Silence {
  std::string module;
  bool never_heard = false;  // it did not come up within startup_s
  double silent_s = 0;       // since its last sign of life (or its start)
};

class Liveness {
 public:
  static constexpr double kMaxLoopGapS = 0.05;  // a turn of the loop takes at most ~5 ms

  explicit Liveness(double dead_after_s = 0.5, double startup_s = 15.0);

  double dead_after_s() const { return dead_after_s_; }

  // Starts watching a module that was just (re)started at `now`.
  void expect(const std::string& module, double now);
  // Stops watching: its process is gone, so there is nothing to time out.
  void forget(const std::string& module);

  // A sign of life. Returns true when it makes the module ready (the first
  // one since expect()); signs from modules not watched are ignored.
  bool heard(const std::string& module, double now);

  // A turn of the supervisor's loop at `now`. Returns true when it comes
  // after a gap (then the time beyond kMaxLoopGapS was not counted).
  bool turn(double now);

  // The modules that have just gone silent for too long (or never came up),
  // each reported once; they are no longer watched afterwards.
  std::vector<Silence> check(double now);

  bool watched(const std::string& module) const { return watch_.count(module) != 0; }
  bool ready(const std::string& module) const;
  // Every watched module has been heard since its start.
  bool all_ready() const;
  std::vector<std::string> not_ready() const;
  // The earliest time check() could report something, for a loop that sleeps.
  std::optional<double> next_deadline() const;

 private:
  struct Watch {
    double since = 0;  // started
    std::optional<double> last;
  };
  double dead_after_s_;
  double startup_s_;
  std::map<std::string, Watch> watch_;
  std::optional<double> last_turn_;
};

}  // namespace hibre::supervisor
