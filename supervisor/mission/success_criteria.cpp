#include "mission/success_criteria.hpp"

#include <cmath>

#include "safe_text/safe_text.hpp"

namespace hibre::mission {
namespace {

using safe_text::number;

// `measured <= bound` (or >= when !at_most), with the sentence when it fails.
template <typename T>
void check(std::vector<std::string>& failures, const char* name, const std::optional<T>& bound,
           const std::optional<T>& measured, bool at_most) {
  if (!bound) return;
  if (!measured) {
    failures.push_back(std::string(name) + ": not measured");
    return;
  }
  // NaN compares false both ways: it must fail, not pass.
  const bool ok = at_most ? (*measured <= *bound) : (*measured >= *bound);
  if (!ok)
    failures.push_back(std::string(name) + ": " + number(*measured) + (at_most ? " > " : " < ") +
                       number(*bound));
}

}  // namespace

std::vector<std::string> failed_criteria(const SuccessCriteria& c, const RunFigures& f) {
  std::vector<std::string> failures;
  if (f.outcome != c.outcome)
    failures.push_back("outcome: " + (f.outcome.empty() ? std::string("(none)") : f.outcome) +
                       ", not " + c.outcome);
  check<int64_t>(failures, "collisions", c.max_collisions, f.collisions, true);
  check(failures, "min_clearance_m", c.min_clearance_m, f.min_clearance_m, false);
  check(failures, "final_feature_error_px", c.max_final_feature_error_px, f.final_feature_error_px,
        true);
  check(failures, "features_out_of_view_frames", c.max_features_out_of_view_frames,
        f.features_out_of_view_frames, true);
  check<double>(failures, "sim_time_s", c.max_sim_time_s, f.sim_time_s, true);
  check(failures, "final_distance_from_start_m", c.max_final_distance_from_start_m,
        f.final_distance_from_start_m, true);
  return failures;
}

}  // namespace hibre::mission
