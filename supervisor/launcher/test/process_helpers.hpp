#pragma once
// Test helpers: temporary folders and scripts, and looking at real processes
// through /proc (the oracle: what the kernel says runs, not what the launcher
// believes).
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "launcher/launcher.hpp"

namespace hibre::launcher::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes an executable /bin/sh script and returns its path.
  std::string script(const std::string& name, const std::string& body) const;

 private:
  std::string path_;
};

std::string read_file(const std::string& path);

// True when the pid exists and is not a zombie.
bool process_running(pid_t pid);
// Live (non-zombie) processes whose process group is `pgid`.
std::vector<pid_t> group_members(pid_t pgid);

// Repeats `done` every 2 ms until it is true or `timeout` passed. Returns
// the last `done()`. With `reap_any`, also reaps every child of this process
// (waitpid(-1)): only for tests with no launcher of their own, which adopt
// orphans as a subreaper.
bool wait_until(const std::function<bool()>& done,
                std::chrono::milliseconds timeout = std::chrono::milliseconds(3000),
                bool reap_any = false);

// Polls the launcher (at the real time) until an event of `kind` for `name`
// arrives or `timeout` passes; every event seen is appended to `seen`.
bool poll_for(Launcher& launcher, Event::Kind kind, const std::string& name,
              std::vector<Event>& seen,
              std::chrono::milliseconds timeout = std::chrono::milliseconds(3000));
// Same, but every poll() is given the fixed time `now` (a fake clock).
bool poll_for_at(Launcher& launcher, Launcher::Clock::time_point now, Event::Kind kind,
                 const std::string& name, std::vector<Event>& seen,
                 std::chrono::milliseconds timeout = std::chrono::milliseconds(3000));

ProcessSpec spec(const std::string& name, std::vector<std::string> argv);

}  // namespace hibre::launcher::test
