#pragma once
// The latency from a laser sweep's publication to the base's motor command
// that used it, in real time (wall clock), through the real processes:
// hibre-sick (the sweep to a validated scan), hibre-avoid (GotoGoal: a wheel
// command per scan) and hibre-base (limits, safety layer, the motors). The
// benchmark plays the hardware: it publishes HIBRE_HW/laser and
// HIBRE_HW/encoders, and times HIBRE_HW/motors. Raw LCM's one-hop latency
// (publish to another LCM instance's handler, same message size) is measured
// in the same run, interleaved, as the anchor.
//
// Which motor command used a sweep: the stamps chain it (scan_t.laser_utime
// is the sweep's, avoid_state_t.scan_utime the scan's; avoid publishes its
// command right after that poster), and the base sends the motors on its
// next period after a command arrives: the first HIBRE_HW/motors the
// benchmark receives after that command.
#include <string>

#include "report/report.hpp"

namespace hibre::bench {

struct LatencyOptions {
  std::string bin_dir;   // where hibre-sick, hibre-avoid, hibre-base are
  int scans = 400;       // sweeps measured (40 per second), after a warm-up
  bool verbose = false;  // the modules' output on stderr instead of a temporary file
  bool routes = true;    // the chain on a route table of its own, as a supervisor's run is
};

// Throws std::runtime_error when a module does not start or the chain gives no command.
void bench_scan_to_motor(Report& report, const LatencyOptions& options);

}  // namespace hibre::bench
