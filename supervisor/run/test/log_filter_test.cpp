// The log's channel filter: what is left out, what is decimated, in which
// order rules apply, and the errors of bad options.
#include "run/log_filter.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hibre::supervisor {
namespace {

TEST(LogFilter, KeepsEverythingWithoutRules) {
  LogFilter f;
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(f.keep("HIBRE_HW/camera"));
  EXPECT_TRUE(f.dropped().empty());
}

TEST(LogFilter, LeavesOutAndDecimatesByPatternMatchedWhole) {
  LogFilterSpec spec;
  spec.exclude = {"HIBRE/.*/status"};
  ASSERT_EQ(add_decimation(spec, "HIBRE_HW/camera=3"), "");
  LogFilter f(spec);
  std::vector<bool> camera;
  for (int i = 0; i < 7; ++i) camera.push_back(f.keep("HIBRE_HW/camera"));
  EXPECT_EQ(camera, (std::vector<bool>{true, false, false, true, false, false, true}));
  EXPECT_FALSE(f.keep("HIBRE/base/status"));
  EXPECT_FALSE(f.keep("HIBRE/tracker/status"));
  EXPECT_TRUE(f.keep("HIBRE/base/statuses"));  // whole match, as LCM's
  EXPECT_TRUE(f.keep("HIBRE_HW/camera2"));
  EXPECT_EQ(f.dropped(), (std::map<std::string, int64_t>{
                             {"HIBRE_HW/camera", 4}, {"HIBRE/base/status", 1}, {"HIBRE/tracker/status", 1}}));
  const auto j = f.to_json();
  EXPECT_EQ(j["decimate"]["HIBRE_HW/camera"], 3);
  EXPECT_EQ(j["exclude"][0], "HIBRE/.*/status");
  EXPECT_EQ(j["dropped"]["HIBRE_HW/camera"], 4);
}

TEST(LogFilter, LeavingOutWinsOverDecimating) {
  LogFilterSpec spec;
  spec.exclude = {"HIBRE_HW/.*"};
  spec.decimate = {{"HIBRE_HW/camera", 2}};
  LogFilter f(spec);
  EXPECT_FALSE(f.keep("HIBRE_HW/camera"));
  EXPECT_FALSE(f.keep("HIBRE_HW/camera"));
}

TEST(LogFilter, BadOptionsSayWhatIsWrong) {
  LogFilterSpec spec;
  EXPECT_NE(add_decimation(spec, "HIBRE_HW/camera").find("expected CHANNEL=N"), std::string::npos);
  EXPECT_NE(add_decimation(spec, "=4").find("expected CHANNEL=N"), std::string::npos);
  EXPECT_NE(add_decimation(spec, "X=0").find("N must be an integer >= 1, not '0'"), std::string::npos);
  EXPECT_NE(add_decimation(spec, "X=2x").find("not '2x'"), std::string::npos);
  EXPECT_NE(add_decimation(spec, "X=").find("not ''"), std::string::npos);
  EXPECT_TRUE(spec.decimate.empty());
  spec.exclude = {"HIBRE/(unclosed"};
  try {
    LogFilter f(spec);
    FAIL() << "a bad pattern was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'HIBRE/(unclosed' is not a regular expression"), std::string::npos);
  }
}

}  // namespace
}  // namespace hibre::supervisor
