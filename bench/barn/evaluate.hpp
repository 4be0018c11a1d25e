#pragma once
// A BARN evaluation: every world of a set times its trials, run on worker
// threads (each trial is independent and deterministic given its seed, so the
// figures do not depend on the thread count), and the rates and score.
#include <vector>

#include "barn/trial.hpp"

namespace hibre::barn {

struct WorldCase {
  world::BarnGrid grid;
  double path_length = 0;  // L, for the score
};

struct Summary {
  int trials = 0;
  double success = 0, collision = 0, timeout = 0;  // rates
  double score = 0;                                 // mean over trials
  double median_time = 0;                           // of the successes (s)
  double avoid_median_us = 0, avoid_p99_us = 0;     // if measured
  std::vector<TrialResult> results;                 // world-major, trial order
};

// Trial k of a world has seed base_seed + k.
Summary evaluate(const std::vector<WorldCase>& worlds, int trials, uint32_t base_seed, int threads,
                 const robot::Geometry& robot, const Protocol& protocol, const TrialConfig& config,
                 bool measure_avoid = false);

}  // namespace hibre::barn
