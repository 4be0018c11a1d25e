#include "app/interface_probe.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace hibre::supervisor {
namespace {

// Why exec failed, for people; E2BIG with the sizes that caused it.
std::string exec_failure(int error, const std::vector<std::string>& args) {
  std::string why = std::strerror(error);
  if (error != E2BIG) return why;
  size_t total = 0, longest = 0;
  for (const auto& a : args) {
    total += a.size() + 1;
    longest = std::max(longest, a.size() + 1);
  }
  // Linux takes at most MAX_ARG_STRLEN (32 pages) per argument.
  return why + ": its command line is too long (" + std::to_string(total) +
         " bytes, the longest argument " + std::to_string(longest) +
         " bytes; the system takes at most " + std::to_string(32 * ::sysconf(_SC_PAGESIZE)) +
         " per argument): are its parameters this large?";
}

}  // namespace

nlohmann::json probe_interface(const std::vector<std::string>& argv_in, double timeout_s) {
  if (argv_in.empty()) throw std::runtime_error("no command");
  std::vector<std::string> args = argv_in;
  args.push_back("--interface");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string cmd = args[0] + " --interface";

  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error(cmd + ": pipe: " + std::strerror(errno));
  // The child writes its exec's errno here (closed by a successful exec), so
  // that a command line too long for the kernel is reported as such, not as
  // "exited with code 127".
  int exec_error[2];
  if (::pipe2(exec_error, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    throw std::runtime_error(cmd + ": pipe: " + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {out[0], out[1], exec_error[0], exec_error[1]}) ::close(fd);
    throw std::runtime_error(cmd + ": fork: " + std::strerror(errno));
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(out[1], 1);
    ::dup2(null, 2);
    ::execv(argv[0], argv.data());
    const int error = errno;
    ssize_t ignored = ::write(exec_error[1], &error, sizeof error);
    (void)ignored;
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(exec_error[1]);
  int error = 0;
  ssize_t got;
  do {
    got = ::read(exec_error[0], &error, sizeof error);
  } while (got < 0 && errno == EINTR);
  ::close(exec_error[0]);
  if (got == static_cast<ssize_t>(sizeof error)) {
    ::close(out[0]);
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    throw std::runtime_error("cannot run " + args[0] + ": " + exec_failure(error, args));
  }
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{out[0], POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    char buf[8192];
    const ssize_t n = ::read(out[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of output
    text.append(buf, static_cast<size_t>(n));
  }
  ::close(out[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) throw std::runtime_error(cmd + ": no answer within " + std::to_string(timeout_s) + " s");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exited with code " + std::to_string(WEXITSTATUS(status))
                                              : "killed by signal " + std::to_string(WTERMSIG(status));
    throw std::runtime_error(cmd + ": " + how + " (is it a hibre module?)");
  }
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw std::runtime_error(cmd + ": did not print an interface as JSON (is it a hibre module?)");
  return j;
}

}  // namespace hibre::supervisor
