#pragma once
// The run's folder, held for the whole run. Two runs writing into one
// folder corrupt each other (the log interleaves, module logs mix), and a
// new run writing over an old one leaves a folder that is neither: so the
// folder is locked (flock, released when the process ends, however it
// ends), and one that already holds files is refused unless the user asks
// for it to be emptied first (--force).
#include <string>

namespace hibre::supervisor {

class RunFolder {
 public:
  // Creates `dir` if needed, locks it, and checks that it is empty; with
  // `force`, empties a folder that holds an earlier run's files instead.
  // Throws std::runtime_error with a message for people when the folder is
  // in use by another run, holds files (without `force`), does not look
  // like a run's folder (with `force`: nothing is deleted then), or cannot
  // be created or locked.
  RunFolder(const std::string& dir, bool force);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::string& path() const { return dir_; }

 private:
  void check_empty(bool force) const;

  std::string dir_;
  int fd_ = -1;
};

}  // namespace hibre::supervisor
