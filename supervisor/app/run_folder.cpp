#include "app/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace hibre::supervisor {
namespace {

namespace fs = std::filesystem;

// Files every run leaves: a folder without any of them was not made by a
// run, and --force must not empty it (--out ~ --force would be a disaster).
const char* const kRunMarks[] = {"run.lcmlog", "summary.json", "supervisor.log", "mission.yaml"};

}  // namespace

RunFolder::RunFolder(const std::string& dir, bool force) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder " + dir + ": " + ec.message());
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0)
    throw std::runtime_error("cannot open the output folder " + dir + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw std::runtime_error("the output folder " + dir +
                               " is in use by another run (locked); give another --out");
    throw std::runtime_error("cannot lock the output folder " + dir + ": " + std::strerror(error));
  }
  try {
    check_empty(force);
  } catch (...) {
    ::close(fd_);  // the destructor does not run for a constructor that throws
    throw;
  }
}

void RunFolder::check_empty(bool force) const {
  const std::string& dir = dir_;
  std::error_code ec;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir, ec)) entries.push_back(e.path());
  if (ec) throw std::runtime_error("cannot list the output folder " + dir + ": " + ec.message());
  if (entries.empty()) return;
  std::string names;
  for (size_t i = 0; i < entries.size() && i < 4; ++i)
    names += (names.empty() ? "" : ", ") + entries[i].filename().string();
  if (entries.size() > 4) names += ", ...";
  if (!force)
    throw std::runtime_error("the output folder " + dir + " already holds files (" + names +
                             "); give another --out, or --force to empty it first");
  bool a_run = false;
  for (const char* mark : kRunMarks) a_run = a_run || fs::exists(fs::path(dir) / mark, ec);
  if (!a_run)
    throw std::runtime_error("the output folder " + dir + " holds files (" + names +
                             ") but no run's (run.lcmlog, summary.json, supervisor.log, "
                             "mission.yaml): not emptied, even with --force");
  for (const auto& e : entries) {
    fs::remove_all(e, ec);
    if (ec)
      throw std::runtime_error("--force: cannot empty the output folder " + dir + ": " +
                               e.string() + ": " + ec.message());
  }
}

RunFolder::~RunFolder() {
  if (fd_ >= 0) ::close(fd_);  // closing it releases the lock
}

}  // namespace hibre::supervisor
