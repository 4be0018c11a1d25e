#pragma once
// LockstepClock: the clock source of `sim` mode. Each step publishes a tick
// naming the members due at it (resending it until acknowledged: LCM is
// best-effort) and waits until every live one has acknowledged it; a module
// that does not within the timeout is declared dead. Modules run their task
// on ticks, so a run goes as fast as the slowest module allows and is
// repeatable.
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "runtime/bus.hpp"

namespace hibre::rt {

struct LockstepOptions {
  int64_t dt_us = 10000;             // simulated time per tick
  double ack_timeout_s = 2.0;        // a live module that misses this is dead
  double startup_timeout_s = 15.0;   // for the first ack of each module
  int resend_ms = 20;                // tick resend period while waiting
};

class LockstepClock {
 public:
  LockstepClock(Bus& bus, std::vector<std::string> modules, LockstepOptions options = {});

  // Advances time by dt and waits for every live module's ack. Returns the
  // modules declared dead during this step (they are no longer waited for).
  std::vector<std::string> step() { return step_to(now_utime_ + options_.dt_us); }
  // The same, to simulated time utime (> now): a tick at utime.
  std::vector<std::string> step_to(int64_t utime);
  // Whether a live member needs a tick at simulated time utime: its
  // acknowledgement of the last tick asked for one at or before utime (a
  // member that has not acknowledged yet needs every one). A clock source
  // that steps its world finer than its members' periods ticks only then,
  // stepping in between without a barrier: same inputs at the same times,
  // far fewer round trips.
  bool needed_at(int64_t utime) const;
  // The members due at a tick at utime, which step and acknowledge it: a
  // member whose last acknowledgement asked for a later time neither steps
  // nor acknowledges, and is not waited for. Computed from the
  // acknowledgements alone (deterministic), and published in the tick, so
  // that members, the supervisor and `replay --verify` read the same set.
  std::vector<std::string> due_at(int64_t utime) const;
  // Called while waiting for acks (e.g. to let the simulator keep its own
  // subscriptions served); optional.
  void on_wait(std::function<void()> fn) { on_wait_ = std::move(fn); }

  int64_t now_utime() const { return now_utime_; }
  int64_t tick() const { return tick_; }
  const std::set<std::string>& live() const { return live_; }
  // Members that acknowledged again after being declared dead, since the
  // last call (they are live again).
  std::vector<std::string> take_readmitted() { return std::exchange(readmitted_, {}); }
  void add_module(const std::string& m) {
    members_.insert(m);
    live_.insert(m);
    next_utime_.erase(m);  // (re)started: every tick until it acknowledges
  }

 private:
  Bus& bus_;
  LockstepOptions options_;
  std::set<std::string> members_;  // every module expected, dead or alive
  std::set<std::string> live_;
  std::vector<std::string> readmitted_;
  std::set<std::string> acked_ever_;
  std::set<std::string> acked_;
  std::map<std::string, int64_t> next_utime_;  // asked by each member's last acknowledgement
  std::map<std::string, int64_t> asked_;       // asked by the acks of the tick in progress
  std::set<std::string> due_;                  // the members due at the tick in progress
  int64_t tick_ = 0;
  int64_t now_utime_ = 0;
  std::function<void()> on_wait_;
};

}  // namespace hibre::rt
