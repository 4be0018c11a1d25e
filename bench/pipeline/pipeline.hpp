#pragma once
// What the real-time pipeline benchmarks share (bench/avoid: a laser sweep to
// the motors; bench/camera: a camera frame to the motors): module processes
// started on the wall clock, the steady clock in microseconds, and raw LCM's
// one hop, the anchor measured in the same run.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "launcher/launcher.hpp"
#include "runtime/bus.hpp"

namespace hibre::bench {

using Clock = std::chrono::steady_clock;

double us_between(Clock::time_point a, Clock::time_point b);
// The folder of the running executable (where the module binaries are too).
std::string own_bin_dir();

// The wall clock's time in microseconds (the modules' clock in wall mode).
int64_t wall_utime();

// hibre-NAME from bin_dir on the wall clock, its output in dir/NAME.log
// unless verbose (then on the benchmark's stderr).
launcher::ProcessSpec wall_module(const std::string& bin_dir, const std::string& name, const std::string& dir,
                                  bool verbose, std::vector<std::string> extra = {});

// Raw LCM, one hop: another LCM instance in a thread stamps each message's
// arrival on the same steady clock as the sender's.
class OneHop {
 public:
  OneHop();
  ~OneHop();
  OneHop(const OneHop&) = delete;
  OneHop& operator=(const OneHop&) = delete;
  // A message of `size` bytes on BENCH/hop, carrying its send time.
  void send(rt::Bus& bus, size_t size);
  // The hops measured so far (us), emptied.
  std::vector<double> take();

 private:
  void run();
  std::atomic<bool> ready_{false}, stop_{false};
  std::mutex mutex_;
  std::vector<double> us_;
  std::thread thread_;
};

}  // namespace hibre::bench
