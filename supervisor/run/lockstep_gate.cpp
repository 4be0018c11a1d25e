#include "run/lockstep_gate.hpp"

#include <cmath>
#include <stdexcept>

namespace hibre::supervisor {

LockstepGate::LockstepGate(std::vector<std::string> members, double ack_wait_s)
    : ack_wait_s_(ack_wait_s),
      members_(members.begin(), members.end()),
      waited_(members.begin(), members.end()) {
  if (!(ack_wait_s > 0) || !std::isfinite(ack_wait_s))
    throw std::invalid_argument("lockstep gate: ack_wait_s must be finite and > 0");
}

void LockstepGate::on_tick(const Tick& tick, double now) {
  if (latest_ && tick.tick < latest_->tick) return;  // a stale resend
  if (latest_ && tick.tick == latest_->tick) {
    if (acted_ && acted_->tick == tick.tick) reack_ = true;
    return;
  }
  latest_ = tick;
  latest_seen_at_ = now;
  // Acknowledgements of older ticks are of no more use.
  acks_.erase(acks_.begin(), acks_.lower_bound(tick.tick));
}

void LockstepGate::on_ack(int64_t tick, const std::string& module) {
  if (members_.count(module) == 0 || left_.count(module) != 0) return;
  // Acknowledging at all makes a member waited-for again (a straggler that
  // caught up, a restarted module).
  waited_.insert(module);
  if (latest_ && tick < latest_->tick) return;
  acks_[tick].insert(module);
}

void LockstepGate::leave(const std::string& module) {
  left_.insert(module);
  waited_.erase(module);
}

void LockstepGate::join(const std::string& module) { left_.erase(module); }

std::vector<std::string> LockstepGate::waiting_for() const {
  std::vector<std::string> out;
  if (!latest_) return out;
  auto it = acks_.find(latest_->tick);
  for (const auto& m : waited_)
    if (it == acks_.end() || it->second.count(m) == 0) out.push_back(m);
  return out;
}

std::optional<double> LockstepGate::deadline() const {
  if (!latest_ || (acted_ && acted_->tick == latest_->tick)) return std::nullopt;
  return latest_seen_at_ + ack_wait_s_;
}

std::optional<Tick> LockstepGate::take_ready(double now) {
  if (!latest_ || (acted_ && acted_->tick == latest_->tick)) return std::nullopt;
  const std::vector<std::string> missing = waiting_for();
  if (!missing.empty()) {
    if (now - latest_seen_at_ < ack_wait_s_) return std::nullopt;
    for (const auto& m : missing) {
      waited_.erase(m);
      stragglers_.push_back(m);
    }
  }
  acted_ = latest_;
  reack_ = false;
  return acted_;
}

std::vector<std::string> LockstepGate::take_stragglers() {
  std::vector<std::string> out;
  out.swap(stragglers_);
  return out;
}

bool LockstepGate::take_reack() {
  const bool r = reack_;
  reack_ = false;
  return r;
}

}  // namespace hibre::supervisor
