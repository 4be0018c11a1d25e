#include "app/console.hpp"

#include <cstdio>

namespace hibre::supervisor {
namespace {
constexpr auto kTtyPeriod = std::chrono::milliseconds(100);
constexpr auto kPlainPeriod = std::chrono::seconds(5);
}  // namespace

Console::Console(bool show_progress, bool tty) : show_(show_progress), tty_(tty) {}

void Console::log_to(const std::string& path) { file_.open(path, std::ios::app); }

void Console::clear() {
  if (tty_ && shown_) std::fputs("\r\033[K", stderr);
  shown_ = false;
}

void Console::line(const std::string& text) {
  clear();
  std::fprintf(stderr, "hibre run: %s\n", text.c_str());
  if (file_) {
    const double t = std::chrono::duration<double>(Clock::now() - start_).count();
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%9.3f ", t);
    file_ << stamp << text << '\n';
    file_.flush();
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
    std::fprintf(stderr, "hibre run: [progress] %s\n", text.c_str());
  }
}

void Console::end_progress() {
  if (tty_ && shown_) std::fputs("\n", stderr);
  shown_ = false;
}

}  // namespace hibre::supervisor
