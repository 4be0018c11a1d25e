#pragma once
// Records every message of the run into an LCM log file (LCM's own format,
// as lcm-logger writes it: readable by lcm-logplayer, lcm-spy and Python's
// lcm.EventLog). It subscribes to every channel on the supervisor's bus, so
// it also records the supervisor's own requests and acknowledgements (LCM
// delivers a process's messages to itself).
//
// The file is flushed often (every kFlushEvery events and on flush()), so
// that a crash loses at most the last few, and is closed by close() or the
// destructor: after SIGINT/SIGTERM the supervisor closes it before exiting.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "bus.hpp"

namespace hibre::supervisor {

class Recorder {
 public:
  static constexpr int64_t kFlushEvery = 256;

  // Creates (truncates) `path`; throws std::runtime_error when it cannot.
  explicit Recorder(const std::string& path);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Subscribes to every channel of `bus`; the bus must outlive the recording.
  void attach(rt::Bus& bus);
  void record(const rt::Message& m);
  void flush();
  void close();  // idempotent; nothing is recorded afterwards

  const std::string& path() const { return path_; }
  int64_t events() const { return events_; }
  int64_t bytes() const { return bytes_; }
  const std::map<std::string, int64_t>& channels() const { return channels_; }
  bool failed() const { return failed_; }  // a write failed (disk full...)

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  int64_t events_ = 0;
  int64_t bytes_ = 0;
  int64_t unflushed_ = 0;
  bool failed_ = false;
  std::map<std::string, int64_t> channels_;
};

}  // namespace hibre::supervisor
