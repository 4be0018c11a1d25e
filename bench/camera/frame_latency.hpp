#pragma once
// The latency from a camera frame's publication to the base's motor command
// that used it, in real time (wall clock), through the real processes:
// hibre-tracker (the frame to the target's features), hibre-servo
// (GotoObject: the servo law on the features, a wheel command) and hibre-base
// (limits, the motors). The benchmark plays the hardware: it publishes
// HIBRE_HW/camera (a PNG frame of the 4-dot target at 10 frames/s, as
// hibre-sim does) and HIBRE_HW/encoders (a robot at rest), and times
// HIBRE_HW/motors. Raw LCM's one hop (a message of the frame's size) is
// measured in the same run, interleaved, as the anchor.
//
// Which motor command used a frame: the servo's poster says which frame its
// command came from (servo_state_t.frame_utime; the servo publishes it right
// after the command), and the base sends the motors when the command
// arrives: the first HIBRE_HW/motors after that command. A frame's latency is
// that of the first command that used it.
#include <string>

#include "report/report.hpp"

namespace hibre::bench {

struct FrameLatencyOptions {
  std::string bin_dir;   // where hibre-tracker, hibre-servo, hibre-base are
  int frames = 200;      // frames measured (10 per second), after a warm-up
  bool verbose = false;  // the modules' output on stderr instead of a temporary file
};

// Throws std::runtime_error when a module does not start or the chain gives no command.
void bench_frame_to_motor(Report& report, const FrameLatencyOptions& options);

}  // namespace hibre::bench
