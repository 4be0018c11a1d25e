#include "runtime/bus_lanes.hpp"

#include <cstdlib>
#include <regex>

namespace hibre::rt {

namespace {
// The lanes' channels, by port offset. One lane: the clock source's. Every
// module sends an acknowledgement per tick, and only the clock source (and
// the supervisor, which follows the barrier) reads them. The motor command
// travels with them: the simulator must have the base's command of a tick
// before the base's acknowledgement of it, and LCM keeps the order of the
// messages of one URL only (each URL has its socket and its receive thread).
// For that reason too the camera frames stay on the main URL with the ticks
// they precede: since they are PNG (a few kB), they cost the processes that
// drop them little.
const std::vector<std::vector<const char*>> kLaneChannels = {{"HIBRE/clock/ack", "HIBRE_HW/motors"}};
}  // namespace

bool lanes_enabled() {
  const char* env = std::getenv("HIBRE_LCM_LANES");
  return env != nullptr && std::string(env) == "1";
}

std::vector<Lane> lanes_of(const std::string& url) {
  // udpm://ADDR:PORT?OPTIONS (PORT and OPTIONS optional; LCM's default port 7667).
  static const std::regex udpm(R"(^udpm://([^:?/]*)(:([0-9]+))?(\?.*)?$)");
  std::smatch m;
  if (!std::regex_match(url, m, udpm)) return {};
  const long port = m[3].matched ? std::strtol(m[3].str().c_str(), nullptr, 10) : 7667;
  std::vector<Lane> lanes;
  long offset = 1;
  for (const auto& chans : kLaneChannels) {
    if (port + offset > 65535) return {};
    lanes.push_back({"udpm://" + m[1].str() + ":" + std::to_string(port + offset) + m[4].str(),
                     std::vector<std::string>(chans.begin(), chans.end())});
    ++offset;
  }
  return lanes;
}

std::optional<size_t> lane_of_channel(const std::vector<Lane>& lanes, const std::string& channel) {
  for (size_t i = 0; i < lanes.size(); ++i)
    for (const auto& c : lanes[i].channels)
      if (c == channel) return i;
  return std::nullopt;
}

std::vector<size_t> lanes_of_pattern(const std::vector<Lane>& lanes, const std::string& pattern) {
  std::vector<size_t> out;
  std::regex re;
  try {
    re = std::regex(pattern, std::regex::extended | std::regex::nosubs);
  } catch (const std::regex_error&) {
    // Not one for std::regex (LCM's GRegex may differ): every lane, so that
    // nothing it would match is missed.
    for (size_t i = 0; i < lanes.size(); ++i) out.push_back(i);
    return out;
  }
  for (size_t i = 0; i < lanes.size(); ++i)
    for (const auto& c : lanes[i].channels)
      if (std::regex_match(c, re)) {
        out.push_back(i);
        break;
      }
  return out;
}

}  // namespace hibre::rt
