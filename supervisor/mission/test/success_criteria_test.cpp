// Success criteria against run figures.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/success_criteria.hpp"

namespace hibre::mission {
namespace {

RunFigures good() {
  RunFigures f;
  f.outcome = "reached";
  f.collisions = 0;
  f.min_clearance_m = 0.3;
  f.final_feature_error_px = 1.5;
  f.features_out_of_view_frames = 0;
  f.sim_time_s = 40;
  f.final_distance_from_start_m = 0.1;
  return f;
}

SuccessCriteria all_set() {
  SuccessCriteria c;
  c.min_clearance_m = 0.2;
  c.max_final_feature_error_px = 2;
  c.max_features_out_of_view_frames = 0;
  c.max_sim_time_s = 60;
  c.max_final_distance_from_start_m = 0.2;
  return c;
}

TEST(SuccessCriteria, AllMetIsSuccess) {
  EXPECT_TRUE(failed_criteria(all_set(), good()).empty());
  EXPECT_TRUE(failed_criteria(SuccessCriteria{}, good()).empty())
      << "defaults: reached, no collision";
}

TEST(SuccessCriteria, EachBoundFailsOnItsOwn) {
  auto fails = [](auto change, const std::string& expected) {
    RunFigures f = good();
    change(f);
    const auto failures = failed_criteria(all_set(), f);
    ASSERT_EQ(failures.size(), 1u) << expected;
    EXPECT_EQ(failures[0], expected);
  };
  fails([](RunFigures& f) { f.outcome = "timeout"; }, "outcome: timeout, not reached");
  fails([](RunFigures& f) { f.collisions = 2; }, "collisions: 2 > 0");
  fails([](RunFigures& f) { f.min_clearance_m = 0.1; }, "min_clearance_m: 0.1 < 0.2");
  fails([](RunFigures& f) { f.final_feature_error_px = 2.5; }, "final_feature_error_px: 2.5 > 2");
  fails([](RunFigures& f) { f.features_out_of_view_frames = 3; },
        "features_out_of_view_frames: 3 > 0");
  fails([](RunFigures& f) { f.sim_time_s = 61; }, "sim_time_s: 61 > 60");
  fails([](RunFigures& f) { f.final_distance_from_start_m = 0.25; },
        "final_distance_from_start_m: 0.25 > 0.2");
  fails([](RunFigures& f) { f.min_clearance_m.reset(); }, "min_clearance_m: not measured");
  fails([](RunFigures& f) { f.final_distance_from_start_m = std::nan(""); },
        "final_distance_from_start_m: nan > 0.2");
}

TEST(SuccessCriteria, BoundsAreInclusive) {
  RunFigures f = good();
  f.min_clearance_m = 0.2;
  f.final_feature_error_px = 2;
  f.sim_time_s = 60;
  EXPECT_TRUE(failed_criteria(all_set(), f).empty());
}

}  // namespace
}  // namespace hibre::mission
