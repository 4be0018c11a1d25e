#include "run/log_filter.hpp"

#include <stdexcept>

namespace hibre::supervisor {

std::string add_decimation(LogFilterSpec& spec, const std::string& arg) {
  const auto eq = arg.rfind('=');
  if (eq == std::string::npos || eq == 0)
    return "'" + arg + "': expected CHANNEL=N (keep 1 message in N)";
  const std::string n_text = arg.substr(eq + 1);
  size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(n_text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != n_text.size() || n < 1)
    return "'" + arg + "': N must be an integer >= 1, not '" + n_text + "'";
  spec.decimate[arg.substr(0, eq)] = n;
  return "";
}

namespace {
std::regex compile(const std::string& pattern) {
  try {
    // LCM's subscriptions are POSIX extended expressions matched whole.
    return std::regex(pattern, std::regex::extended | std::regex::nosubs);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument("log channel pattern '" + pattern +
                                "' is not a regular expression: " + e.what());
  }
}
}  // namespace

LogFilter::LogFilter(LogFilterSpec spec) : spec_(std::move(spec)) {
  // Exclusions first: a channel both left out and decimated is left out.
  for (const auto& p : spec_.exclude) rules_.push_back({p, compile(p), 0});
  for (const auto& [p, n] : spec_.decimate) {
    if (n < 1) throw std::invalid_argument("log decimation of '" + p + "' must be >= 1");
    rules_.push_back({p, compile(p), n});
  }
}

bool LogFilter::keep(const std::string& channel) {
  if (rules_.empty()) return true;
  auto [it, fresh] = channels_.try_emplace(channel);
  Channel& c = it->second;
  if (fresh)
    for (const auto& r : rules_)
      if (std::regex_match(channel, r.re)) {
        c.rule = &r;
        break;
      }
  const int64_t k = c.seen++;
  if (c.rule == nullptr || (c.rule->every > 0 && k % c.rule->every == 0)) return true;
  ++dropped_[channel];
  return false;
}

nlohmann::json LogFilter::to_json() const {
  return {{"exclude", spec_.exclude}, {"decimate", spec_.decimate}, {"dropped", dropped_}};
}

}  // namespace hibre::supervisor
