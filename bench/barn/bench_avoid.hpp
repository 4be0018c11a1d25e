#pragma once
// The AVOID core's time per 361-beam scan, measured inside BARN trials (real
// scans of real clutter, the step as the module will call it).
#include "report/report.hpp"

namespace hibre::barn {

void bench_avoid(hibre::bench::Report& report);

}  // namespace hibre::barn
