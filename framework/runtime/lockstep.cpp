#include "runtime/lockstep.hpp"

#include <hibre/clock_tick_t.hpp>
#include <hibre/tick_ack_t.hpp>

#include "runtime/module.hpp"

namespace hibre::rt {

LockstepClock::LockstepClock(Bus& bus, std::vector<std::string> modules, LockstepOptions options)
    : bus_(bus), options_(options), members_(modules.begin(), modules.end()), live_(members_) {
  bus_.subscribe(kAckChannel, [this](const Message& m) {
    hibre::tick_ack_t ack{};
    if (!decode(m.data, m.size, ack)) return;
    // A member declared dead that acknowledges again was only stalled (a
    // loaded machine can deschedule a process for seconds): it is waited
    // for again from the next tick on, so the run does not go on without
    // it (free-running, flooding the log) while it is alive.
    if (members_.count(ack.module) && !live_.count(ack.module)) {
      live_.insert(ack.module);
      next_utime_.erase(ack.module);
      readmitted_.push_back(ack.module);
    }
    if (ack.tick != tick_) return;
    // An acknowledgement sent again for a resent tick may ask later (its
    // reply flag was spent on the first): the first of the tick holds.
    if (acked_.insert(ack.module).second) asked_[ack.module] = ack.next_utime;
    acked_ever_.insert(ack.module);
  });
}

bool LockstepClock::needed_at(int64_t utime) const {
  bool any_active = false;
  for (const auto& m : live_) {
    auto it = next_utime_.find(m);
    if (!acked_ever_.count(m) || it == next_utime_.end() || it->second == 0) return true;
    if (it->second < 0) continue;  // acts on the others' ticks
    any_active = true;
    if (it->second <= utime) return true;
  }
  return !any_active;  // only passive members (or none): every step
}

std::vector<std::string> LockstepClock::step_to(int64_t utime) {
  ++tick_;
  now_utime_ = utime;
  acked_.clear();
  asked_.clear();
  hibre::clock_tick_t t{};
  t.tick = tick_;
  t.utime = now_utime_;
  const int64_t start = monotonic_utime();
  int64_t last_send = 0;
  std::vector<std::string> dead;
  // Sent at once even when no member is live, so that a stalled one sees
  // the clock again and can come back.
  bus_.publish(kTickChannel, t);
  last_send = start;
  for (;;) {
    bool all = true;
    for (const auto& m : live_)
      if (!acked_.count(m)) all = false;
    if (all) break;
    const int64_t now = monotonic_utime();
    if (now - last_send >= options_.resend_ms * 1000) {
      bus_.publish(kTickChannel, t);
      last_send = now;
    }
    for (auto it = live_.begin(); it != live_.end();) {
      const double limit = acked_ever_.count(*it) ? options_.ack_timeout_s
                                                  : options_.startup_timeout_s;
      if (!acked_.count(*it) && static_cast<double>(now - start) * 1e-6 > limit) {
        dead.push_back(*it);
        it = live_.erase(it);
      } else {
        ++it;
      }
    }
    bus_.handle(1);
    if (on_wait_) on_wait_();
  }
  for (const auto& [m, next] : asked_) next_utime_[m] = next;
  asked_.clear();
  return dead;
}

}  // namespace hibre::rt
