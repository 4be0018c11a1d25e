#pragma once
// Laser benchmark: scans per second (361 beams, 180 degrees, 8 m) in the
// densest BARN world, from random free poses, with the brute-force raycast
// (every shape for every beam) as the anchor measured in the same run.
#include "report/report.hpp"

namespace hibre::world {

// Adds its figures to the report. Takes about 3 s.
void bench_laser(hibre::bench::Report& report);

}  // namespace hibre::world
