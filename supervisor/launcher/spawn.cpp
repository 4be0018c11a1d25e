#include "launcher/spawn.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "launcher/launch_error.hpp"

extern char** environ;

namespace hibre::launcher {
namespace {

// What the child reports through the pipe when it cannot exec.
struct ChildFailure {
  int stage;  // one of the Stage values
  int error;  // errno
};
enum Stage : int { kStageDeathSignal = 1, kStageStdin, kStageOutput, kStageChdir, kStageExec };

const char* stage_text(int stage) {
  switch (stage) {
    case kStageDeathSignal:
      return "setting its parent-death signal";
    case kStageStdin:
      return "opening /dev/null as stdin";
    case kStageOutput:
      return "redirecting its output";
    case kStageChdir:
      return "changing to its working directory";
    case kStageExec:
      return "exec";
  }
  return "starting";
}

std::string errno_text(int error) { return std::strerror(error); }

std::string prefix(const ProcessSpec& spec) { return "cannot start '" + spec.name + "': "; }

// Checks one candidate path; returns "" when it is a usable executable, else why not.
std::string check_executable(const std::string& path) {
  struct stat st{};
  if (stat(path.c_str(), &st) != 0) return path + ": " + errno_text(errno);
  if (S_ISDIR(st.st_mode)) return path + ": is a directory";
  if (!S_ISREG(st.st_mode)) return path + ": not a regular file";
  if (access(path.c_str(), X_OK) != 0) return path + ": not executable (" + errno_text(errno) + ")";
  return "";
}

std::vector<std::string> build_environment(const std::map<std::string, std::string>& additions) {
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string key = entry.substr(0, entry.find('='));
    if (additions.count(key) == 0) env.push_back(entry);
  }
  for (const auto& [key, value] : additions) env.push_back(key + "=" + value);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  out.reserve(strings.size() + 1);
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Only async-signal-safe calls from here on: the launcher may run in a
// process with other threads (LCM), whose locks the child must never touch.
[[noreturn]] void report_and_exit(int pipe_fd, int stage) {
  const ChildFailure failure{stage, errno};
  ssize_t ignored = write(pipe_fd, &failure, sizeof failure);
  (void)ignored;
  _exit(127);
}

[[noreturn]] void run_child(const char* executable, char* const* argv, char* const* envp,
                            const char* working_dir, int output_fd, int pipe_fd, pid_t parent) {
  setpgid(0, 0);
  // Dies with the launcher even when the launcher is SIGKILLed. If the parent
  // died before this line, the death signal will never come: exit now.
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) report_and_exit(pipe_fd, kStageDeathSignal);
  if (getppid() != parent) _exit(127);

  // Ignored signals and the blocked mask survive exec; a module must start
  // with defaults whatever the supervisor did with its own signals.
  struct sigaction dfl{};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  for (int sig = 1; sig < NSIG; ++sig) {
    if (sig != SIGKILL && sig != SIGSTOP) sigaction(sig, &dfl, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);

  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd < 0 || dup2(null_fd, STDIN_FILENO) < 0) report_and_exit(pipe_fd, kStageStdin);
  if (output_fd >= 0) {
    if (dup2(output_fd, STDOUT_FILENO) < 0 || dup2(output_fd, STDERR_FILENO) < 0)
      report_and_exit(pipe_fd, kStageOutput);
  }
  if (working_dir != nullptr && chdir(working_dir) != 0) report_and_exit(pipe_fd, kStageChdir);
  // Descriptors the supervisor opened without O_CLOEXEC (sockets, logs) must
  // not leak into modules. Best effort: old kernels lack close_range.
  close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);
  execve(executable, argv, envp);
  report_and_exit(pipe_fd, kStageExec);
}

int open_output(const ProcessSpec& spec) {
  if (spec.output_path.empty()) return -1;
  const int fd = open(spec.output_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw LaunchError(prefix(spec) + "output file " + spec.output_path + ": " + errno_text(errno));
  return fd;
}

}  // namespace

std::string resolve_executable(const ProcessSpec& spec) {
  if (spec.argv.empty() || spec.argv[0].empty())
    throw LaunchError(prefix(spec) + "no executable given (argv is empty)");
  const std::string& name = spec.argv[0];
  if (name.find('/') != std::string::npos) {
    const std::string why = check_executable(name);
    if (!why.empty()) throw LaunchError(prefix(spec) + why);
    return name;
  }
  std::string path;
  if (auto it = spec.env.find("PATH"); it != spec.env.end()) {
    path = it->second;
  } else if (const char* p = std::getenv("PATH")) {
    path = p;
  } else {
    path = "/usr/local/bin:/usr/bin:/bin";
  }
  std::string first_reason;
  std::istringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    const std::string why = check_executable(candidate);
    if (why.empty()) return candidate;
    // A file that exists but cannot run is more telling than "not found".
    if (first_reason.empty() && access(candidate.c_str(), F_OK) == 0) first_reason = why;
  }
  if (!first_reason.empty()) throw LaunchError(prefix(spec) + first_reason);
  throw LaunchError(prefix(spec) + name + ": not found in PATH (" + path + ")");
}

pid_t spawn(const ProcessSpec& spec, const std::string& executable,
            const std::function<void(pid_t)>& on_forked) {
  if (!spec.working_dir.empty()) {
    struct stat st{};
    if (stat(spec.working_dir.c_str(), &st) != 0)
      throw LaunchError(prefix(spec) + "working directory " + spec.working_dir + ": " +
                        errno_text(errno));
    if (!S_ISDIR(st.st_mode))
      throw LaunchError(prefix(spec) + "working directory " + spec.working_dir +
                        ": not a directory");
  }
  // Everything the child needs is built before fork: it may not allocate.
  std::vector<std::string> args = spec.argv;
  std::vector<std::string> env = build_environment(spec.env);
  std::vector<char*> argv = pointers(args);
  std::vector<char*> envp = pointers(env);
  const char* working_dir = spec.working_dir.empty() ? nullptr : spec.working_dir.c_str();

  const int output_fd = open_output(spec);
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    const int error = errno;
    if (output_fd >= 0) close(output_fd);
    throw LaunchError(prefix(spec) + "pipe: " + errno_text(error));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    if (output_fd >= 0) close(output_fd);
    throw LaunchError(prefix(spec) + "fork: " + errno_text(error));
  }
  if (pid == 0) {
    close(pipe_fds[0]);
    run_child(executable.c_str(), argv.data(), envp.data(), working_dir, output_fd, pipe_fds[1],
              parent);
  }
  // Both sides set the group, so that it exists whichever runs first; EACCES
  // here only means the child has already exec'd (and set it itself).
  setpgid(pid, pid);
  close(pipe_fds[1]);
  if (output_fd >= 0) close(output_fd);
  if (on_forked) on_forked(pid);

  ChildFailure failure{};
  ssize_t n;
  do {
    n = read(pipe_fds[0], &failure, sizeof failure);
  } while (n < 0 && errno == EINTR);
  close(pipe_fds[0]);
  if (n == 0) return pid;  // the pipe closed on exec: the program runs

  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (n != static_cast<ssize_t>(sizeof failure))
    throw LaunchError(prefix(spec) + executable + ": the child ended before exec");
  std::string what = prefix(spec) + stage_text(failure.stage);
  if (failure.stage == kStageChdir) what += " " + spec.working_dir;
  if (failure.stage == kStageExec) what += " " + executable;
  throw LaunchError(what + ": " + errno_text(failure.error));
}

}  // namespace hibre::launcher
