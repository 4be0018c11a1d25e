#pragma once
#include "report/report.hpp"

namespace hibre::sim {

// The simulator core alone (no LCM): real-time factor of stepping a world with
// its default sensor rates (laser 40 Hz, camera 10 Hz, dt 5 ms), in the empty
// room and in a dense BARN world.
void bench_sim(hibre::bench::Report& report);

}  // namespace hibre::sim
