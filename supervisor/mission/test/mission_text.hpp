#pragma once
// A small valid mission, as text, for tests to read or to break one line of.
#include <stdexcept>
#include <string>

namespace hibre::mission::test {

inline const char* kValidMission = R"(name: unit
description: a mission for unit tests
world: empty-room
clock: wall
timeout_s: 30
seed: 7
modules:
  - name: sim
    binary: hibre-sim
  - name: base
    binary: /opt/hibre/bin/hibre-base
    parameters: {max_v: 0.5, mode: "fast", limits: [1, 2]}
    restart: {when: on_failure, max_restarts: 2, initial_delay_s: 0.25, max_delay_s: 4, factor: 3}
  - name: servo
    binary: hibre-servo
    restart: always
tasks:
  - name: follow-wall
    module: servo
    service: FollowWall
    args: {distance: 0.8}
    timeout_s: 20
    on_exception:
      features_lost: {retry: 2, then: skip}
      default: skip
  - module: base
    service: SetVelocity
    args: {v: 0.1, w: 0, duration: 2}
    timeout_s: 3
  - module: base
    service: SetVelocity
    timeout_s: 3.5
on_exception:
  default: abort
  timeout: {retry: 1}
  obstacle: skip
success:
  max_collisions: 1
  min_clearance_m: 0.1
  max_sim_time_s: 25
)";

// The 1-based line of the first line containing `needle` (the oracle for
// error positions).
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) throw std::logic_error("line_of: no '" + needle + "'");
  int line = 1;
  for (size_t i = 0; i < at; ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

// `text` with the first `from` replaced by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("replaced: no '" + from + "'");
  return text.replace(at, from.size(), to);
}

}  // namespace hibre::mission::test
