#pragma once
// Logging: every hibre process logs through spdlog in one format, on stderr:
//   [2026-12-15 07:30:00.123] [sick] [warning] frame refused: ...
// (time, process name, level, message). stdout stays for a program's output
// (--help, --interface, a CLI's answers).
#include <chrono>
#include <cstdint>
#include <string>

#include <spdlog/spdlog.h>

namespace hibre::rt {

// Makes spdlog's default logger a stderr logger named process_name at
// `level` (trace, debug, info, warning, error, critical, off). Throws
// std::invalid_argument on an unknown level. Call it once, first thing.
void init_logging(const std::string& process_name, const std::string& level = "info");

// The level names init_logging accepts, for a CLI's --log-level check.
const char* const* log_level_names();

// At most `burst` messages, then one per `every` of steady time, and says how
// many it held back: a broken sensor must not flood the log. Not a clock of
// the module (lockstep runs stay deterministic: it only decides what is shown).
class LogLimiter {
 public:
  explicit LogLimiter(int burst = 5, std::chrono::milliseconds every = std::chrono::seconds(1))
      : burst_(burst), every_(every) {}
  // True when this occurrence should be logged; *held is the number of
  // occurrences not logged since the last one that was.
  bool allow(int64_t* held = nullptr);

 private:
  int burst_;
  std::chrono::milliseconds every_;
  int64_t shown_ = 0;
  int64_t held_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace hibre::rt
