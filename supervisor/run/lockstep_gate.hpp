#pragma once
// When the supervisor may act on a lockstep tick.
//
// Under the sim clock the supervisor is one of the members the simulator
// waits for at every tick. It acts on tick T (gives the sequencer time T,
// sends the requests that follow) only once every other live member has
// acknowledged T: the replies and posters of T are then all in, and no module
// is inside its task. Only then does it acknowledge T itself. So a request
// reaches its module between two ticks, at a simulated time set by the
// mission and not by the scheduler, and a lockstep run repeats; and the
// simulator never runs more than a tick ahead of the recorder.
//
// A member that has not acknowledged within `ack_wait_s` of the tick is
// passed over (reported once, as a straggler) and waited for again once it
// acknowledges a tick, so that a stuck module slows the run once, not at
// every tick. Members that died leave; restarted ones join when they ack.
//
// Pure: ticks, acknowledgements and time (monotonic seconds) are inputs.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hibre::supervisor {

struct Tick {
  int64_t tick = 0;
  int64_t utime = 0;  // simulated microseconds
};

class LockstepGate {
 public:
  // `members`: the modules that acknowledge ticks, not the supervisor itself.
  explicit LockstepGate(std::vector<std::string> members, double ack_wait_s = 0.5);

  // A tick from the clock source (maybe a resend of one already seen).
  void on_tick(const Tick& tick, double now);
  void on_ack(int64_t tick, const std::string& module);
  void leave(const std::string& module);  // died: not waited for
  void join(const std::string& module);   // back: waited for from its next acknowledgement

  // The newest tick, once it is ready to act on (every waited-for member has
  // acknowledged it, or ack_wait_s has passed); each tick is returned once.
  std::optional<Tick> take_ready(double now);
  // Members passed over since the last call (they did not acknowledge in time).
  std::vector<std::string> take_stragglers();

  // The newest tick seen, whether acted on or not.
  std::optional<Tick> latest() const { return latest_; }
  // The last tick acted on (and that the supervisor acknowledges).
  std::optional<Tick> acted() const { return acted_; }
  // A tick was seen again after it was acted on: the clock source has not
  // got the supervisor's acknowledgement yet (or is waiting for others), so
  // the supervisor acknowledges again. Cleared by the call.
  bool take_reack();
  // Who the newest tick still waits for.
  std::vector<std::string> waiting_for() const;
  // When take_ready() will give the newest tick even without its acknowledgements.
  std::optional<double> deadline() const;

 private:
  double ack_wait_s_;
  std::set<std::string> members_;
  std::set<std::string> left_;
  std::set<std::string> waited_;  // members acknowledging in time
  std::optional<Tick> latest_;
  double latest_seen_at_ = 0;
  std::optional<Tick> acted_;
  std::map<int64_t, std::set<std::string>> acks_;  // by tick, for the newest ticks
  std::vector<std::string> stragglers_;
  bool reack_ = false;
};

}  // namespace hibre::supervisor
