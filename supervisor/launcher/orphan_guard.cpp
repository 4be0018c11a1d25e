#include "launcher/orphan_guard.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include "launcher/launch_error.hpp"

namespace hibre::launcher {
namespace {

// One record on the socket. The reader reassembles records split across reads.
struct Record {
  int32_t op;  // 'W' watch, 'F' forget
  int32_t pgid;
};

// The guardian's whole life. Async-signal-safe calls only: it is a fork of a
// process that may have other threads.
[[noreturn]] void run_guardian(int read_fd) {
  setpgid(0, 0);
  struct sigaction ignore{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGTSTP, SIGTTIN, SIGTTOU, SIGPIPE})
    sigaction(sig, &ignore, nullptr);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);

  // Hold nothing of the launcher's but the socket: a held descriptor would keep
  // a pipe or socket of the supervisor open after it died.
  constexpr int kPipeFd = 3;
  if (read_fd != kPipeFd) {
    dup2(read_fd, kPipeFd);
    close(read_fd);
  }
  const int null_fd = open("/dev/null", O_RDWR);
  if (null_fd >= 0) {
    dup2(null_fd, 0);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
  }
  close_range(kPipeFd + 1, ~0U, 0);

  pid_t groups[OrphanGuard::kMaxGroups];
  int count = 0;
  char buffer[sizeof(Record) * 64];
  size_t filled = 0;
  for (;;) {
    const ssize_t n = read(kPipeFd, buffer + filled, sizeof buffer - filled);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the launcher's process is gone (or closed us)
    filled += static_cast<size_t>(n);
    size_t used = 0;
    for (; filled - used >= sizeof(Record); used += sizeof(Record)) {
      Record r;
      std::memcpy(&r, buffer + used, sizeof r);
      if (r.op == 'W' && count < OrphanGuard::kMaxGroups && r.pgid > 1) {
        groups[count++] = r.pgid;
      } else if (r.op == 'F') {
        for (int i = 0; i < count; ++i) {
          if (groups[i] == r.pgid) {
            groups[i] = groups[--count];
            break;
          }
        }
      }
    }
    std::memmove(buffer, buffer + used, filled - used);
    filled -= used;
  }
  for (int i = 0; i < count; ++i) kill(-groups[i], SIGKILL);
  _exit(0);
}

}  // namespace

OrphanGuard::OrphanGuard() {
  // A socket pair rather than a pipe: send() with MSG_NOSIGNAL cannot raise
  // SIGPIPE in the supervisor should the guardian have been killed.
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw LaunchError(std::string("orphan guard: socketpair: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    close(fds[0]);
    close(fds[1]);
    throw LaunchError(std::string("orphan guard: fork: ") + std::strerror(error));
  }
  if (pid == 0) {
    close(fds[1]);
    run_guardian(fds[0]);
  }
  close(fds[0]);
  guardian_pid_ = pid;
  write_fd_ = fds[1];
}

OrphanGuard::~OrphanGuard() {
  close(write_fd_);
  int status = 0;
  while (waitpid(guardian_pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

bool OrphanGuard::send(char op, pid_t pgid) {
  const Record r{op, static_cast<int32_t>(pgid)};
  ssize_t n;
  do {
    n = ::send(write_fd_, &r, sizeof r, MSG_NOSIGNAL);
  } while (n < 0 && errno == EINTR);
  return n == static_cast<ssize_t>(sizeof r);
}

bool OrphanGuard::watch(pid_t pgid) {
  if (static_cast<int>(watched_.size()) >= kMaxGroups) return false;
  if (!send('W', pgid)) return false;
  watched_.push_back(pgid);
  return true;
}

bool OrphanGuard::forget(pid_t pgid) {
  auto it = std::find(watched_.begin(), watched_.end(), pgid);
  if (it == watched_.end()) return false;
  watched_.erase(it);
  return send('F', pgid);
}

}  // namespace hibre::launcher
