#pragma once
// The supervisor's part in the lockstep.
//
// Under the sim clock the supervisor is a member the simulator waits for at
// every tick, like a module. When tick T arrives, everything the modules
// published while they ran tick T-1 has arrived before it: they published it
// before acknowledging T-1, and the simulator sent T only once every member
// had acknowledged T-1. So the supervisor acts on tick T at once — it gives
// the sequencer time T and the replies that came before the tick, and sends
// the requests that follow — and acknowledges T once those requests are
// ACCEPTED. A request then reaches its module after the module's tick T and
// before its tick T+1: at a simulated time set by the mission, not by the
// scheduler, so lockstep runs repeat. The supervisor runs each tick beside
// the modules, not after them, and the simulator never runs more than a tick
// ahead of the recorder.
//
// The follower also watches the members' acknowledgements, to name one that
// holds the clock up (no acknowledgement within `ack_wait_s` of a tick):
// reported once, and again only after it has acknowledged a tick since. Only
// the members a tick names as due acknowledge it (LockstepClock::due_at):
// the others are not waited for.
//
// Pure: ticks, acknowledgements and time (monotonic seconds) are inputs.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace hibre::supervisor {

struct Tick {
  Tick() = default;
  Tick(int64_t t, int64_t u, std::optional<std::set<std::string>> d = std::nullopt)
      : tick(t), utime(u), due(std::move(d)) {}
  int64_t tick = 0;
  int64_t utime = 0;  // simulated microseconds
  // The members that acknowledge it (clock_tick_t.due); none: every member.
  std::optional<std::set<std::string>> due;
};

class LockstepFollower {
 public:
  // `members`: the modules that acknowledge ticks, not the supervisor itself.
  explicit LockstepFollower(std::vector<std::string> members, double ack_wait_s = 0.5);

  // A tick from the clock source. True when it is new (the supervisor is to
  // act on it); false for a resend or a stale one.
  bool on_tick(const Tick& tick, double now);
  void on_ack(int64_t tick, const std::string& module);
  void leave(const std::string& module);  // died: not expected to acknowledge
  void join(const std::string& module);   // (re)started: expected again

  // The new tick to act on, once.
  std::optional<Tick> take_new();
  // The tick was sent again after the supervisor took it: the clock source
  // waits (for the supervisor's acknowledgement, lost, or for others), so
  // the supervisor acknowledges again. Cleared by the call.
  bool take_reack();
  // Members that have not acknowledged the newest tick within ack_wait_s.
  std::vector<std::string> take_late(double now);

  std::optional<Tick> latest() const { return latest_; }
  // Who is due at the newest tick and has not acknowledged it yet.
  std::vector<std::string> waiting_for() const;

 private:
  double ack_wait_s_;
  std::set<std::string> members_;
  std::set<std::string> left_;
  std::set<std::string> reported_;  // late, and not acknowledged since
  std::optional<Tick> latest_;
  double latest_seen_at_ = 0;
  bool taken_ = false;
  bool reack_ = false;
  std::map<int64_t, std::set<std::string>> acks_;  // by tick, newest ticks only
};

}  // namespace hibre::supervisor
