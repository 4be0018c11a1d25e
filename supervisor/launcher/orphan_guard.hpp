#pragma once
// A tiny guardian process that kills the launcher's process groups when the
// launcher's process dies without cleaning up (SIGKILL, a crash, Ctrl-C with
// no handler).
//
// PR_SET_PDEATHSIG already kills each direct child then, but not the child's
// own children (a module started through a shell script, a helper a module
// forks). The guardian is forked when the launcher is built, holds one end of
// a socket pair whose other end only the launcher's process holds, and learns
// each process group as it is created. When the socket reads end-of-file — the
// launcher's process is gone, however it went — it SIGKILLs every group it
// still knows and exits. It sits in its own process group and ignores the
// terminal's signals, so Ctrl-C cannot take it down before it has done that.
//
// Limits: a descendant that leaves its process group (setsid, setpgid) is
// out of reach; so is everything if the guardian itself is SIGKILLed.
#include <sys/types.h>

#include <vector>

namespace hibre::launcher {

class OrphanGuard {
 public:
  static constexpr int kMaxGroups = 1024;  // the guardian's fixed table (it may not allocate)

  OrphanGuard();   // forks the guardian; throws LaunchError when it cannot
  ~OrphanGuard();  // closes the socket; the guardian kills what is still watched, then is reaped
  OrphanGuard(const OrphanGuard&) = delete;
  OrphanGuard& operator=(const OrphanGuard&) = delete;

  // Start or stop watching a process group. Best effort, never throws: the
  // direct child still has its death signal if this fails. Forget a group
  // once it is empty, so a recycled id is never killed.
  bool watch(pid_t pgid);
  bool forget(pid_t pgid);

  pid_t pid() const { return guardian_pid_; }
  const std::vector<pid_t>& watched() const { return watched_; }

 private:
  bool send(char op, pid_t pgid);

  pid_t guardian_pid_ = -1;
  int write_fd_ = -1;
  std::vector<pid_t> watched_;
};

}  // namespace hibre::launcher
