#include "run/liveness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::supervisor {

Liveness::Liveness(double dead_after_s, double startup_s)
    : dead_after_s_(dead_after_s), startup_s_(startup_s) {
  if (!(dead_after_s > 0) || !std::isfinite(dead_after_s) || !(startup_s > 0) ||
      !std::isfinite(startup_s))
    throw std::invalid_argument("liveness: dead_after_s and startup_s must be finite and > 0");
}

void Liveness::expect(const std::string& module, double now) { watch_[module] = Watch{now, {}}; }

void Liveness::forget(const std::string& module) { watch_.erase(module); }

bool Liveness::heard(const std::string& module, double now) {
  auto it = watch_.find(module);
  if (it == watch_.end()) return false;
  const bool first = !it->second.last;
  if (!it->second.last || now > *it->second.last) it->second.last = now;
  return first;
}

bool Liveness::turn(double now) {
  const bool gap = last_turn_ && now - *last_turn_ > kMaxLoopGapS;
  if (gap) {
    // The supervisor was deaf: move every clock on by that time (never past
    // now: a module heard since, on the re-read, stays heard at now).
    const double deaf = now - *last_turn_ - kMaxLoopGapS;
    for (auto& [name, w] : watch_) {
      w.since = std::min(now, w.since + deaf);
      if (w.last) w.last = std::min(now, *w.last + deaf);
    }
  }
  if (!last_turn_ || now > *last_turn_) last_turn_ = now;
  return gap;
}

std::vector<Silence> Liveness::check(double now) {
  std::vector<Silence> out;
  for (auto it = watch_.begin(); it != watch_.end();) {
    const Watch& w = it->second;
    const double since = w.last ? *w.last : w.since;
    const double limit = w.last ? dead_after_s_ : startup_s_;
    if (now - since > limit) {
      out.push_back({it->first, !w.last, now - since});
      it = watch_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

bool Liveness::ready(const std::string& module) const {
  auto it = watch_.find(module);
  return it != watch_.end() && it->second.last.has_value();
}

bool Liveness::all_ready() const { return not_ready().empty(); }

std::vector<std::string> Liveness::not_ready() const {
  std::vector<std::string> out;
  for (const auto& [name, w] : watch_)
    if (!w.last) out.push_back(name);
  return out;
}

std::optional<double> Liveness::next_deadline() const {
  std::optional<double> next;
  for (const auto& [name, w] : watch_) {
    const double t = w.last ? *w.last + dead_after_s_ : w.since + startup_s_;
    if (!next || t < *next) next = t;
  }
  return next;
}

}  // namespace hibre::supervisor
