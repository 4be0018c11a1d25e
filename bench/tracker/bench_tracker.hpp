#pragma once
// Tracker benchmark: time per 640x480 frame (Kalman window and loss handling
// on) beside ViSP's vpDot2 tracking the same 4 dots on the same rendered
// frames in the same run, and the full-frame detection time.
#include "report/report.hpp"

namespace hibre::tracker {

void bench_tracker(hibre::bench::Report& report);

}  // namespace hibre::tracker
