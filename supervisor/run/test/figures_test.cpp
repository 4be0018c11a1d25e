// The figures of a run from ground-truth samples, against analytic values.
#include "run/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mission/mission_parser.hpp"

namespace hibre::supervisor {
namespace {

TruthSample at(int64_t utime, double x, double y) {
  TruthSample s;
  s.utime = utime;
  s.x = x;
  s.y = y;
  s.min_clearance = 1.0;
  return s;
}

TEST(FigureMeter, PathLengthOfASquareIsItsPerimeter) {
  FigureMeter m;
  int64_t t = 0;
  const double side = 1.5;
  const double corners[5][2] = {{0, 0}, {side, 0}, {side, side}, {0, side}, {0, 0}};
  for (int c = 0; c < 4; ++c) {
    for (int i = 0; i < 100; ++i) {
      const double f = i / 100.0;
      m.add_truth(at(t += 5000, corners[c][0] + f * (corners[c + 1][0] - corners[c][0]),
                     corners[c][1] + f * (corners[c + 1][1] - corners[c][1])));
    }
    for (int i = 0; i < 20; ++i) {  // turning in place adds no length
      TruthSample s = at(t += 5000, corners[c + 1][0], corners[c + 1][1]);
      s.theta = i * 0.1;
      m.add_truth(s);
    }
  }
  const Figures& f = m.figures();
  EXPECT_NEAR(f.path_length_m, 4 * side, 1e-12);
  EXPECT_NEAR(*f.final_distance_from_start_m, 0.0, 1e-12);
  EXPECT_EQ(f.samples, 4 * 120);
  EXPECT_EQ(*f.first_utime, 5000);
  EXPECT_EQ(*f.last_utime, t);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_EQ(*f.min_clearance_m, 1.0);
}

TEST(FigureMeter, TheSimulatorsNoObstacleIsNoClearance) {
  // hibre-sim writes 1e9 when the world has nothing to approach.
  FigureMeter m;
  TruthSample s = at(1, 0, 0);
  s.min_clearance = 1e9;
  m.add_truth(s);
  s.utime = 2;
  m.add_truth(s);
  EXPECT_FALSE(m.figures().min_clearance_m.has_value());
  EXPECT_EQ(m.figures().samples, 2);
}

TEST(FigureMeter, ADiagonalGivesItsLengthAndDistance) {
  FigureMeter m;
  m.add_truth(at(1, 0, 0));
  m.add_truth(at(2, 3, 4));
  m.add_truth(at(2, 100, 100));  // a repeated stamp: ignored
  m.add_truth(at(1, 100, 100));  // an older one too
  EXPECT_DOUBLE_EQ(m.figures().path_length_m, 5.0);
  EXPECT_DOUBLE_EQ(*m.figures().final_distance_from_start_m, 5.0);
  EXPECT_EQ(m.figures().samples, 2);
}

TEST(FigureMeter, ClearanceIsTheMinimumAndCollisionsAreCountedAsTouches) {
  FigureMeter m;
  const double clearance[] = {0.8, 0.3, 0.0, 0.0, 0.2, 0.0, 0.5};
  const bool touching[] = {false, false, true, true, false, true, false};
  for (int i = 0; i < 7; ++i) {
    TruthSample s = at(i + 1, 0.1 * i, 0);
    s.min_clearance = clearance[i];
    s.collision = touching[i];
    s.collided_with = touching[i] ? "wall-" + std::to_string(i) : "";
    m.add_truth(s);
  }
  const Figures& f = m.figures();
  EXPECT_EQ(*f.min_clearance_m, 0.0);
  EXPECT_EQ(f.collisions, 2) << "two touches, of 2 and 1 samples";
  EXPECT_EQ(*f.first_collision_utime, 3);
  EXPECT_EQ(f.first_collision_with, "wall-2");
}

TEST(FigureMeter, ACollisionInTheFirstSampleCounts) {
  FigureMeter m;
  TruthSample s = at(1, 0, 0);
  s.collision = true;
  m.add_truth(s);
  EXPECT_EQ(m.figures().collisions, 1);
}

TEST(FigureMeter, CameraFramesAreMatchedWithTheTruthOfTheirTime) {
  FigureMeter m;
  auto truth = [&](int64_t t, int in_view) {
    TruthSample s = at(t, 0, 0);
    s.n_points = 4;
    s.n_in_view = in_view;
    m.add_truth(s);
  };
  EXPECT_FALSE(m.figures().features_out_of_view_frames) << "no frame yet: not measured";
  m.add_camera_frame(100);  // the sim publishes the frame first...
  truth(100, 4);            // ...then the truth of the same step
  truth(105, 3);            // no frame at 105: not counted
  m.add_camera_frame(110);
  truth(110, 3);
  truth(120, 0);
  m.add_camera_frame(120);  // after its truth: matched with it
  m.add_camera_frame(125);  // its truth never comes (the run ended)
  m.add_camera_frame(90);   // older than the last truth: no match
  EXPECT_EQ(m.figures().camera_frames, 3);
  EXPECT_EQ(m.figures().features_out_of_view_frames, 2);
}

TEST(FigureMeter, NoTargetMeansTheFeatureFigureIsNotMeasured) {
  FigureMeter m;
  m.add_camera_frame(1);
  m.add_truth(at(1, 0, 0));  // n_points 0: the world has no target
  EXPECT_EQ(m.figures().camera_frames, 1);
  EXPECT_FALSE(m.figures().features_out_of_view_frames);
}

TEST(FigureMeter, NonFinitePosesAreNotMeasured) {
  FigureMeter m;
  m.add_truth(at(1, 0, 0));
  m.add_truth(at(2, NAN, 0));
  m.add_truth(at(3, 1, 0));
  EXPECT_DOUBLE_EQ(m.figures().path_length_m, 1.0);
  EXPECT_EQ(m.figures().samples, 2);
}

TEST(FeatureError, IsTheLargestDotDistanceUnderTheBestPairing) {
  const Pixels desired{{260, 180}, {380, 180}, {380, 300}, {260, 300}};
  // The same square, dots listed in another order, each moved by a known
  // offset: the largest is 5 px (a 3-4-5 triangle).
  const Pixels dots{{380 + 1, 300}, {260, 180 - 2}, {260 + 3, 300 + 4}, {380, 180 + 0.5}};
  EXPECT_DOUBLE_EQ(*feature_error_px(dots, desired), 5.0);
  EXPECT_DOUBLE_EQ(*feature_error_px(desired, desired), 0.0);
  EXPECT_FALSE(feature_error_px({}, {}));
  EXPECT_FALSE(feature_error_px(dots, Pixels(desired.begin(), desired.begin() + 3)));
}

TEST(FeatureError, TheMeterMeasuresItAtTheLastSample) {
  FigureMeter m;
  m.set_desired_points({{100, 100}, {200, 100}});
  TruthSample s = at(1, 0, 0);
  s.points_px = {{110, 100}, {200, 100}};
  m.add_truth(s);
  EXPECT_DOUBLE_EQ(*m.figures().final_feature_error_px, 10.0);
  s.utime = 2;
  s.points_px = {{101, 100}, {200, 100}};
  m.add_truth(s);
  EXPECT_DOUBLE_EQ(*m.figures().final_feature_error_px, 1.0);
  FigureMeter without;
  without.add_truth(s);
  EXPECT_FALSE(without.figures().final_feature_error_px) << "no desired points: not measured";
}

TEST(FeatureError, TheDesiredPointsAreTheLastTasksSStar) {
  const mission::Mission m = mission::parse_mission_text(R"(world: w
timeout_s: 60
modules:
  - {name: servo, binary: hibre-servo}
tasks:
  - {module: servo, service: GotoObject, timeout_s: 5, args: {s_star_px: [[1, 2], [3, 4]]}}
  - {module: servo, service: GotoObject, timeout_s: 5, args: {s_star_px: [[5, 6.5]]}}
  - {module: servo, service: Other, timeout_s: 5, args: {s_star_px: "not points"}}
)", "m.yaml");
  const auto d = desired_points(m);
  ASSERT_TRUE(d);
  EXPECT_EQ(*d, (Pixels{{5, 6.5}}));
  mission::Mission none = m;
  for (auto& t : none.tasks) t.request.args = nlohmann::json::object();
  EXPECT_FALSE(desired_points(none));
}

}  // namespace
}  // namespace hibre::supervisor
