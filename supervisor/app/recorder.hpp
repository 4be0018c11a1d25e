#pragma once
// Records every message of the run into an LCM log file (LCM's own format,
// as lcm-logger writes it: readable by lcm-logplayer, lcm-spy and Python's
// lcm.EventLog).
//
// It subscribes to every channel on the supervisor's own Bus (one socket
// per URL for the whole process: with an LCM instance of its own, every
// message of the run was copied and received twice in the supervisor, its
// biggest cost in a profile of fig05), with a queue deep enough: LCM drops a
// message when every subscription to its channel already has its queue
// full (30 messages by default), and a recorder must not lose any when its
// loop is late. It records the supervisor's own requests and
// acknowledgements too: LCM delivers multicast to the sender's socket.
//
// It runs in a thread of its own, on its own Bus (the supervisor's record
// bus): every message of the run comes to it, and in lockstep the
// supervisor acknowledges every tick, so recording on the supervisor's loop
// put the log's writes and wake-ups on the barrier's path (the supervisor was
// the last to acknowledge 45% of fig14's ticks). The log's order is its
// socket's order either way.
//
// The file is flushed often (every kFlushEvery events and on flush()), so
// that a crash loses at most the last few, and is closed by close() or the
// destructor: after SIGINT/SIGTERM the supervisor closes it before exiting.
//
// A write that fails (a full disk) ends the recording: the file is cut back
// to the end of the last whole flushed message, so that it stays readable
// to its end, and every message from there on is counted as lost. events()
// and channels() then describe what the file holds.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "run/log_filter.hpp"
#include "runtime/bus.hpp"

namespace hibre::supervisor {

class Recorder {
 public:
  static constexpr int64_t kFlushEvery = 256;

  static constexpr int kQueueCapacity = 100000;  // messages waiting for drain()

  // Creates (truncates) `path` and subscribes to every channel of `bus`
  // (with routes, every message of the run comes to its inbox); throws
  // std::runtime_error when the file cannot be created. `filter` leaves channels out or decimates them (hibre run
  // --log-exclude, --log-decimate).
  Recorder(const std::string& path, rt::Bus& bus, LogFilterSpec filter = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Stops the thread after what has come on the bus so far, then closes
  // the file. Idempotent; nothing is recorded afterwards. The figures below
  // are the thread's: read them after close().
  void close();

  const std::string& path() const { return path_; }
  int64_t events() const { return events_; }
  int64_t bytes() const { return bytes_; }
  const std::map<std::string, int64_t>& channels() const { return channels_; }
  const LogFilter& filter() const { return filter_; }
  // The newest lockstep tick recorded (0 before the first): the supervisor
  // acknowledges a tick only once the recorder is at most one behind, so
  // that the simulator never runs more than a tick ahead of the log and the
  // recorder's socket cannot overflow on a loaded machine.
  int64_t recorded_tick() const { return recorded_tick_.load(std::memory_order_acquire); }
  bool failed() const { return failed_; }  // a write failed (disk full...)
  const std::string& error() const { return error_; }  // why, when failed()
  int64_t lost() const { return lost_; }  // messages not in the file because of it

 private:
  void record_loop();  // the thread: the bus's messages until stop_
  void on_message(const rt::Message& m);
  void flush();
  void fail(int error);  // a write failed: cut back to the last whole message, stop

  std::string path_;
  LogFilter filter_;
  rt::Bus& bus_;
  std::unique_ptr<lcm::LogFile> log_;
  int64_t events_ = 0;
  int64_t bytes_ = 0;
  int64_t unflushed_ = 0;
  std::atomic<bool> failed_{false};  // read by the supervisor while the thread records
  std::string error_;
  int64_t lost_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> recorded_tick_{0};
  std::thread thread_;
  std::map<std::string, int64_t> channels_;
  // What the file held at the last successful flush.
  long good_offset_ = 0;
  int64_t good_events_ = 0, good_bytes_ = 0;
  std::map<std::string, int64_t> good_channels_;
};

}  // namespace hibre::supervisor
