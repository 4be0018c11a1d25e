#include "run/run_waits.hpp"

namespace hibre::supervisor {

bool RunWaits::await_delivery(bool all_delivered, double now) const {
  return !all_delivered && now < delivery_until_;
}

void RunWaits::stop_sent(int64_t id, std::string name) {
  stop_requests_.push_back({id, std::move(name)});
}

bool RunWaits::await_stop_replies(const Answers& answers, double now) const {
  if (!stop_until_ || now >= *stop_until_) return false;
  for (const auto& s : stop_requests_)
    if (!answers(s.id).final) return true;
  return false;
}

std::vector<std::string> RunWaits::stop_report(const Answers& answers) const {
  std::vector<std::string> lines;
  for (const auto& s : stop_requests_) {
    const Answer a = answers(s.id);
    if (!a.final)
      lines.push_back("no final reply to the stop request " + s.name);
    else if (!a.done)
      lines.push_back(s.name + ": " + a.text);
  }
  return lines;
}

void RunWaits::stage_begins(const RunState::ShutdownStage& stage, double now) {
  stage_stop_ = stage.stop;
  stage_until_ = stage.wait_s ? std::optional<double>(now + *stage.wait_s) : std::nullopt;
}

bool RunWaits::await_stage(const std::function<bool(const std::string&)>& stopping, bool any_active,
                           double now) const {
  if (!stage_until_) return any_active;
  if (now >= *stage_until_) return false;
  for (const auto& n : stage_stop_)
    if (stopping(n)) return true;
  return false;
}

bool RunWaits::new_signal(int count) {
  if (count <= signals_seen_) return false;
  signals_seen_ = count;
  return true;
}

}  // namespace hibre::supervisor
