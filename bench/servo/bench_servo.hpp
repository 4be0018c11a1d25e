#pragma once
// Benchmark of the servo law: time per control period on a 4-point task with
// vpPioneerPan's Jacobian, beside vpServo::computeControlLaw on the same task
// in the same run (the anchor).
#include "report/report.hpp"

namespace hibre::servo {

// Adds the figures to `report` (medians over many repetitions, in us).
void bench_servo(hibre::bench::Report& report);

}  // namespace hibre::servo
