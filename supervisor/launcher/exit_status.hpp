#pragma once
// How a child process ended: its exit code, or the signal that killed it.
#include <string>

namespace hibre::launcher {

struct ExitStatus {
  bool signaled = false;  // killed by a signal (then `signal` is set), else exited
  int code = 0;           // exit code when !signaled
  int signal = 0;         // signal number when signaled
  bool core_dumped = false;

  // From the status word of waitpid(). Only for terminated children
  // (WIFEXITED or WIFSIGNALED); anything else is a caller's bug and aborts.
  static ExitStatus from_wait_status(int wait_status);
  static ExitStatus exited(int code);
  static ExitStatus killed(int signal);

  bool success() const { return !signaled && code == 0; }
  // "exited with code 1", "killed by signal 9 (SIGKILL)".
  std::string describe() const;
};

bool operator==(const ExitStatus& a, const ExitStatus& b);
inline bool operator!=(const ExitStatus& a, const ExitStatus& b) { return !(a == b); }

}  // namespace hibre::launcher
