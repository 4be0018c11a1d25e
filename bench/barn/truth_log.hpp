#pragma once
// The simulator's ground truth of a run, read back from its run.lcmlog
// (HIBRE_SIM/truth, hibre.ground_truth_t): what `hibre bench barn` judges a
// trial on, as the supervisor's own figures come from it.
#include <string>
#include <vector>

#include "barn/campaign.hpp"

namespace hibre::barn {

inline const char* const kTruthChannel = "HIBRE_SIM/truth";

// Samples in log order, times from the first one. A missing or unreadable
// log gives no samples and says why in *error (a message that does not
// decode is skipped and counted there).
std::vector<TruthSample> read_truth(const std::string& lcmlog, std::string* error);

}  // namespace hibre::barn
