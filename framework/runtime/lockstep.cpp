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
    // Only the members named in the tick acknowledge it; the clock
    // source keeps to what it published (a stray ack changes nothing).
    if (ack.tick != tick_ || !due_.count(ack.module)) return;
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

std::vector<std::string> LockstepClock::due_at(int64_t utime) const {
  // A member that asked for the very next step (it replied, or the
  // supervisor sent requests, at the last tick) makes the tick one for all:
  // a module that got a request meanwhile acknowledges it and can say it
  // replied (tick_ack_t.next_utime), as when every member acknowledged
  // every tick; so the ticks are the same as then.
  bool all = false;
  for (const auto& m : live_) {
    auto it = next_utime_.find(m);
    if (tick_ > 0 && it != next_utime_.end() && it->second == now_utime_ + 1) all = true;
  }
  std::vector<std::string> due;
  for (const auto& m : members_) {
    auto it = next_utime_.find(m);
    // Dead members are named (not waited for), so that one that was only
    // stalled can acknowledge and come back; one that has not acknowledged
    // since it was (re)admitted is due at every tick; the passive (-1) and
    // every-step (0) ones too.
    if (all || !live_.count(m) || !acked_ever_.count(m) || it == next_utime_.end() || it->second <= 0 ||
        it->second <= utime)
      due.push_back(m);
  }
  return due;
}

std::vector<std::string> LockstepClock::step_to(int64_t utime) {
  hibre::clock_tick_t t{};
  t.due = due_at(utime);
  t.n_due = static_cast<int16_t>(t.due.size());
  due_ = std::set<std::string>(t.due.begin(), t.due.end());
  ++tick_;
  now_utime_ = utime;
  acked_.clear();
  asked_.clear();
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
      if (due_.count(m) && !acked_.count(m)) all = false;
    if (all) break;
    const int64_t now = monotonic_utime();
    if (now - last_send >= options_.resend_ms * 1000) {
      bus_.publish(kTickChannel, t);
      last_send = now;
    }
    for (auto it = live_.begin(); it != live_.end();) {
      const double limit = acked_ever_.count(*it) ? options_.ack_timeout_s
                                                  : options_.startup_timeout_s;
      if (due_.count(*it) && !acked_.count(*it) && static_cast<double>(now - start) * 1e-6 > limit) {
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
