#pragma once
#include "report/report.hpp"

namespace hibre::lines {

// Per-frame cost of the wall/floor boundary tracker (modules/lines) on a
// rendered approach along a wall: tracking (median, p99) against ViSP's
// vpMeLine::track alone on the same frames, and detection.
void bench_lines(hibre::bench::Report& report);

}  // namespace hibre::lines
