#pragma once
// When a mission counts as a success: the sequencer's outcome plus bounds on
// the run's figures. The figures come from the simulator's ground truth and
// the logged posters (the supervisor measures them), never from the modules'
// own claims; this file only compares.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hibre::mission {

struct SuccessCriteria {
  std::string outcome = "reached";  // the outcome required
  int64_t max_collisions = 0;
  std::optional<double> min_clearance_m;  // closest approach to any obstacle
  std::optional<double> max_final_feature_error_px;
  std::optional<int64_t> max_features_out_of_view_frames;
  std::optional<double> max_sim_time_s;
  std::optional<double> max_final_distance_from_start_m;  // for missions that return home
};

// What the supervisor measured over a run. An unset figure was not measured;
// a criterion on it then fails (a mission cannot pass on a figure it lacks).
struct RunFigures {
  std::string outcome;
  int64_t collisions = 0;
  std::optional<double> min_clearance_m;
  std::optional<double> final_feature_error_px;
  std::optional<int64_t> features_out_of_view_frames;
  double sim_time_s = 0;
  std::optional<double> final_distance_from_start_m;
};

// The criteria that fail, one sentence each ("collisions: 2 > 0"); empty
// means success.
std::vector<std::string> failed_criteria(const SuccessCriteria& criteria,
                                         const RunFigures& figures);

}  // namespace hibre::mission
