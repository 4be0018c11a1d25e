#include "runtime/logging.hpp"

#include <stdexcept>

#include <spdlog/sinks/stdout_sinks.h>

namespace hibre::rt {

namespace {
const char* const kLevels[] = {"trace", "debug", "info", "warning", "error", "critical", "off", nullptr};
}

const char* const* log_level_names() { return kLevels; }

void init_logging(const std::string& process_name, const std::string& level) {
  // spdlog's own from_str maps an unknown name to "off": refuse it instead.
  spdlog::level::level_enum l = spdlog::level::info;
  bool known = false;
  for (int i = 0; kLevels[i]; ++i)
    if (level == kLevels[i]) {
      l = static_cast<spdlog::level::level_enum>(i);
      known = true;
    }
  if (!known) throw std::invalid_argument("unknown log level '" + level + "' (trace, debug, info, warning, error, critical, off)");
  auto logger = std::make_shared<spdlog::logger>(process_name, std::make_shared<spdlog::sinks::stderr_sink_mt>());
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(l);
  // Errors reach the terminal (or the supervisor's log file) at once.
  logger->flush_on(spdlog::level::warn);
  spdlog::set_default_logger(std::move(logger));
}

bool LogLimiter::allow(int64_t* held) {
  const auto now = std::chrono::steady_clock::now();
  const bool show = shown_ < burst_ || now - last_ >= every_;
  if (!show) {
    ++held_;
    return false;
  }
  if (held) *held = held_;
  held_ = 0;
  ++shown_;
  last_ = now;
  return true;
}

}  // namespace hibre::rt
