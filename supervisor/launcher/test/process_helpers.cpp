#include "process_helpers.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace hibre::launcher::test {
namespace {

// Fields of /proc/PID/stat after the command (which may hold spaces and parentheses).
bool read_stat(pid_t pid, char& state, pid_t& pgrp) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text)) return false;
  const auto close = text.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream rest(text.substr(close + 1));
  pid_t ppid = 0;
  rest >> state >> ppid >> pgrp;
  return static_cast<bool>(rest);
}

}  // namespace

TempDir::TempDir() {
  std::string templ = (std::filesystem::temp_directory_path() / "hibre-launcher-XXXXXX").string();
  if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = templ;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::script(const std::string& name, const std::string& body) const {
  const std::string p = file(name);
  std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
  chmod(p.c_str(), 0755);
  return p;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool process_running(pid_t pid) {
  char state = 0;
  pid_t pgrp = 0;
  return read_stat(pid, state, pgrp) && state != 'Z' && state != 'X';
}

std::vector<pid_t> group_members(pid_t pgid) {
  std::vector<pid_t> out;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string n = entry.path().filename().string();
    if (n.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(n));
    char state = 0;
    pid_t pgrp = 0;
    if (read_stat(pid, state, pgrp) && pgrp == pgid && state != 'Z' && state != 'X')
      out.push_back(pid);
  }
  return out;
}

bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                bool reap_any) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    while (reap_any && waitpid(-1, &status, WNOHANG | __WALL) > 0) {
    }
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= end) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool poll_for_at(Launcher& launcher, Launcher::Clock::time_point now, Event::Kind kind,
                 const std::string& name, std::vector<Event>& seen,
                 std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    bool found = false;
    for (auto& e : launcher.poll(now)) {
      found = found || (e.kind == kind && e.name == name);
      seen.push_back(std::move(e));
    }
    if (found) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

bool poll_for(Launcher& launcher, Event::Kind kind, const std::string& name,
              std::vector<Event>& seen, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    bool found = false;
    for (auto& e : launcher.poll()) {
      found = found || (e.kind == kind && e.name == name);
      seen.push_back(std::move(e));
    }
    if (found) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

ProcessSpec spec(const std::string& name, std::vector<std::string> argv) {
  ProcessSpec s;
  s.name = name;
  s.argv = std::move(argv);
  return s;
}

}  // namespace hibre::launcher::test
