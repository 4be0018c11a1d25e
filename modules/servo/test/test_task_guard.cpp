// The rules of a GotoObject task around the law (task_guard.hpp): input
// freshness and usability, acquisition, the soft start.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "servo/task_guard.hpp"

namespace hibre::servo {
namespace {

FeaturesSample tracking(int n, int64_t utime) {
  FeaturesSample f;
  f.utime = utime;
  f.n_points = n;
  f.valid = true;
  f.state = "tracking";
  for (int i = 0; i < n; ++i) f.points.push_back({100.0 + i, 200.0, true, "ok"});
  return f;
}

TEST(TaskGuard, FeaturesMustHaveComeBeFreshAndMatchTheTask) {
  EXPECT_EQ(features_problem(nullptr, 4, 0, 0.5), "no features from the tracker");
  const FeaturesSample f = tracking(4, 1000000);
  EXPECT_EQ(features_problem(&f, 4, 1500000, 0.5), "");  // exactly max_age_s old: still fresh
  EXPECT_EQ(features_problem(&f, 4, 1500001, 0.5), "the latest features are 0.500001 s old");
  EXPECT_EQ(features_problem(&f, 3, 1000000, 0.5),
            "the tracker gives 4 points, the task has 3 (tracker state tracking)");
}

TEST(TaskGuard, FeaturesMustBeTrackedAndEveryPointValidAndFinite) {
  FeaturesSample lost = tracking(4, 0);
  lost.valid = false;
  lost.state = "lost";
  lost.reason = "dot 1: out_of_image";
  EXPECT_EQ(features_problem(&lost, 4, 0, 0.5), "tracker state lost: dot 1: out_of_image");
  FeaturesSample bad = tracking(4, 0);
  bad.points[2].valid = false;
  bad.points[2].status = "occluded";
  EXPECT_EQ(features_problem(&bad, 4, 0, 0.5), "point 2 is not valid (occluded)");
  FeaturesSample nan = tracking(4, 0);
  nan.points[3].v = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(features_problem(&nan, 4, 0, 0.5), "point 3 is not valid (ok)");
}

TEST(TaskGuard, OdometryMustHaveComeBeFreshAndHaveAFinitePan) {
  EXPECT_EQ(odometry_problem(nullptr, 0, 0.5), "no odometry from the base");
  OdometrySample o{1000000, 0.2};
  EXPECT_EQ(odometry_problem(&o, 1200000, 0.5), "");
  EXPECT_EQ(odometry_problem(&o, 2000000, 0.5), "the latest odometry is 1 s old");
  o.pan = std::numeric_limits<double>::infinity();
  EXPECT_EQ(odometry_problem(&o, 1000000, 0.5), "the odometry's pan angle is not finite");
}

TEST(TaskGuard, AcquisitionWaitsThenNamesWhatWasMissing) {
  EXPECT_EQ(acquire("", "", 0, 1), Acquisition::Servo);
  EXPECT_EQ(acquire("", "", 5, 1), Acquisition::Servo);  // late but complete: it servos
  EXPECT_EQ(acquire("no features", "", 0.99, 1), Acquisition::Wait);
  EXPECT_EQ(acquire("no features", "", 1, 1), Acquisition::FeaturesLost);
  EXPECT_EQ(acquire("", "no odometry", 1, 1), Acquisition::NoOdometry);
  EXPECT_EQ(acquire("no features", "no odometry", 2, 1), Acquisition::FeaturesLost);
}

TEST(TaskGuard, TheSoftStartGrowsFromZeroToOneOverTheRamp) {
  EXPECT_EQ(soft_start(0, 0.5), 0);
  EXPECT_DOUBLE_EQ(soft_start(0.125, 0.5), 0.25);
  EXPECT_EQ(soft_start(0.5, 0.5), 1);
  EXPECT_EQ(soft_start(3, 0.5), 1);
  EXPECT_EQ(soft_start(0, 0), 1);  // no ramp: the full command at once
}

TEST(TaskGuard, NumbersPrintShort) {
  EXPECT_EQ(format(0.5), "0.5");
  EXPECT_EQ(format(30), "30");
}

}  // namespace
}  // namespace hibre::servo
