#include "barn/truth_log.hpp"

#include <lcm/lcm-cpp.hpp>

#include <hibre/ground_truth_t.hpp>

namespace hibre::barn {

std::vector<TruthSample> read_truth(const std::string& lcmlog, std::string* error) {
  std::vector<TruthSample> out;
  lcm::LogFile log(lcmlog, "r");
  if (!log.good()) {
    if (error) *error = lcmlog + ": cannot open the run's log";
    return out;
  }
  int64_t first = -1;
  int bad = 0;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel != kTruthChannel) continue;
    hibre::ground_truth_t t;
    if (t.decode(e->data, 0, e->datalen) < 0) {
      ++bad;
      continue;
    }
    if (first < 0) first = t.utime;
    out.push_back({static_cast<double>(t.utime - first) * 1e-6, t.x, t.y, t.collision != 0});
  }
  if (error && bad > 0) *error = lcmlog + ": " + std::to_string(bad) + " truth messages did not decode";
  if (error && out.empty() && bad == 0) *error = lcmlog + ": no " + kTruthChannel + " message";
  return out;
}

}  // namespace hibre::barn
