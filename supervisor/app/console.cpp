#include "app/console.hpp"

#include <cstdio>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>

#include "safe_text/safe_text.hpp"

namespace hibre::supervisor {
namespace {
constexpr auto kTtyPeriod = std::chrono::milliseconds(100);
constexpr auto kPlainPeriod = std::chrono::seconds(5);
// A line that says something went wrong is logged as such (the text is the
// same; the level is for whoever filters).
spdlog::level::level_enum level_of(const std::string& text) {
  if (text.rfind("ERROR", 0) == 0 || text.rfind("INTERNAL ERROR", 0) == 0) return spdlog::level::err;
  if (text.rfind("WARNING", 0) == 0) return spdlog::level::warn;
  return spdlog::level::info;
}

}  // namespace

spdlog::logger& diagnostics() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto l = std::make_shared<spdlog::logger>("hibre run",
                                              std::make_shared<spdlog::sinks::stderr_sink_mt>());
    l->set_pattern("%n: %v");
    l->set_level(spdlog::level::info);
    return l;
  }();
  return *logger;
}

Console::Console(bool show_progress, bool tty) : show_(show_progress), tty_(tty) {}

void Console::log_to(const std::string& path) {
  try {
    file_ = std::make_shared<spdlog::logger>(
        "supervisor.log", std::make_shared<spdlog::sinks::basic_file_sink_st>(path));
  } catch (const spdlog::spdlog_ex& e) {
    diagnostics().warn("WARNING: no supervisor.log: {}", e.what());
    return;
  }
  file_->set_pattern("%v");
  file_->flush_on(spdlog::level::trace);  // every line: the file is read during runs
}

void Console::clear() {
  if (tty_ && shown_) std::fputs("\r\033[K", stderr);
  shown_ = false;
}

void Console::line(const std::string& raw) {
  // Lines quote files and modules' output: NUL would cut them short and
  // escape sequences would drive the terminal.
  const std::string text = safe_text::printable(raw);
  clear();
  const auto level = level_of(text);
  diagnostics().log(level, text);
  if (file_) {
    // Stamped with seconds since the supervisor's start, the run's own clock.
    const double t = std::chrono::duration<double>(Clock::now() - start_).count();
    file_->log(level, "{:9.3f} {}", t, text);
  }
}

void Console::progress(const std::string& text) {
  if (!show_) return;
  const auto now = Clock::now();
  if (now - last_progress_ < (tty_ ? kTtyPeriod : kPlainPeriod)) return;
  last_progress_ = now;
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s", text.c_str());
    std::fflush(stderr);
    shown_ = true;
  } else {
    diagnostics().info("[progress] {}", text);
  }
}

void Console::end_progress() {
  if (tty_ && shown_) std::fputs("\n", stderr);
  shown_ = false;
}

}  // namespace hibre::supervisor
