#include "run/lockstep_follower.hpp"

#include <cmath>
#include <stdexcept>

namespace hibre::supervisor {

LockstepFollower::LockstepFollower(std::vector<std::string> members, double ack_wait_s)
    : ack_wait_s_(ack_wait_s), members_(members.begin(), members.end()) {
  if (!(ack_wait_s > 0) || !std::isfinite(ack_wait_s))
    throw std::invalid_argument("lockstep follower: ack_wait_s must be finite and > 0");
}

bool LockstepFollower::on_tick(const Tick& tick, double now) {
  if (latest_ && tick.tick <= latest_->tick) {
    if (tick.tick == latest_->tick && taken_) reack_ = true;
    return false;
  }
  latest_ = tick;
  latest_seen_at_ = now;
  taken_ = false;
  reack_ = false;
  // Acknowledgements of older ticks are of no more use.
  acks_.erase(acks_.begin(), acks_.lower_bound(tick.tick));
  return true;
}

void LockstepFollower::on_ack(int64_t tick, const std::string& module) {
  if (members_.count(module) == 0 || left_.count(module) != 0) return;
  reported_.erase(module);
  if (latest_ && tick < latest_->tick) return;
  acks_[tick].insert(module);
}

void LockstepFollower::leave(const std::string& module) { left_.insert(module); }

void LockstepFollower::join(const std::string& module) {
  left_.erase(module);
  reported_.erase(module);
}

std::optional<Tick> LockstepFollower::take_new() {
  if (!latest_ || taken_) return std::nullopt;
  taken_ = true;
  return latest_;
}

bool LockstepFollower::take_reack() {
  const bool r = reack_;
  reack_ = false;
  return r;
}

std::vector<std::string> LockstepFollower::waiting_for() const {
  std::vector<std::string> out;
  if (!latest_) return out;
  auto it = acks_.find(latest_->tick);
  const auto& due = latest_->due;
  for (const auto& m : members_)
    if (left_.count(m) == 0 && (!due || due->count(m)) && (it == acks_.end() || it->second.count(m) == 0))
      out.push_back(m);
  return out;
}

std::vector<std::string> LockstepFollower::take_late(double now) {
  std::vector<std::string> out;
  if (!latest_ || now - latest_seen_at_ < ack_wait_s_) return out;
  for (const auto& m : waiting_for())
    if (reported_.insert(m).second) out.push_back(m);
  return out;
}

}  // namespace hibre::supervisor
