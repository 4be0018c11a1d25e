#include "launcher/exit_status.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <cstring>

namespace hibre::launcher {

ExitStatus ExitStatus::from_wait_status(int wait_status) {
  if (WIFEXITED(wait_status)) return exited(WEXITSTATUS(wait_status));
  if (WIFSIGNALED(wait_status)) {
    ExitStatus s = killed(WTERMSIG(wait_status));
    s.core_dumped = WCOREDUMP(wait_status);
    return s;
  }
  std::abort();  // stopped/continued statuses are never asked for (no WUNTRACED)
}

ExitStatus ExitStatus::exited(int exit_code) {
  ExitStatus s;
  s.code = exit_code;
  return s;
}

ExitStatus ExitStatus::killed(int sig) {
  ExitStatus s;
  s.signaled = true;
  s.signal = sig;
  return s;
}

std::string ExitStatus::describe() const {
  if (!signaled) return "exited with code " + std::to_string(code);
  std::string text = "killed by signal " + std::to_string(signal);
  if (const char* abbrev = sigabbrev_np(signal)) text += std::string(" (SIG") + abbrev + ")";
  if (core_dumped) text += ", core dumped";
  return text;
}

bool operator==(const ExitStatus& a, const ExitStatus& b) {
  return a.signaled == b.signaled && a.code == b.code && a.signal == b.signal;
}

}  // namespace hibre::launcher
