#pragma once
// The supervisor's messages: event lines (a module died, a task ended) on
// stderr and in the run folder's supervisor.log, and the one progress line,
// rewritten in place on a terminal, printed now and then otherwise (so that
// a captured stderr stays short).
#include <chrono>
#include <memory>
#include <string>

#include <spdlog/logger.h>

namespace hibre::supervisor {

// The supervisor's diagnostics on stderr, "hibre run: what" (spdlog).
spdlog::logger& diagnostics();

class Console {
 public:
  // `show_progress`: keep a progress line at all; `tty`: stderr is a terminal.
  Console(bool show_progress, bool tty);

  // Also writes every line to `path` (stamped with seconds since the start).
  void log_to(const std::string& path);
  void line(const std::string& text);     // an event line
  void progress(const std::string& text); // the progress line, rate-limited
  void end_progress();                    // leaves the progress line (a newline on a terminal)

 private:
  void clear();
  using Clock = std::chrono::steady_clock;
  bool show_;
  bool tty_;
  bool shown_ = false;  // a progress line is on the terminal
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_progress_{};
  std::shared_ptr<spdlog::logger> file_;  // supervisor.log, when log_to() was called
};

}  // namespace hibre::supervisor
