// Detection of the wall/floor boundary in rendered frames, against the
// projection of the true boundary.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "frames.hpp"
#include "lines/detector.hpp"

namespace hibre::lines::test {
namespace {

// A left wall 1 m away along +x, the camera at the origin panned left by 20
// degrees (the floor shows from about 2.6 m ahead only).
const render::Scene kLeftWall = wall_scene({-5, 1}, {1000, 1});
const render::Scene kRightWall = wall_scene({-5, -1}, {1000, -1});

TEST(Detector, FindsTheLeftWallsBoundary) {
  const WallFrame f = render_wall(kLeftWall, camera_at(0, 0, 0.35));
  const LineConfig c = config(Side::left);
  const auto det = detect_boundary(view(f.image), c);
  ASSERT_TRUE(det.has_value());
  const ImageLine l = *normalized_line(det->line.A, det->line.B, det->line.C, c.camera);
  EXPECT_LT(angle_diff(l.theta, f.truth.theta), 0.005);
  EXPECT_LT(pixel_distance_at_row(l, f.truth, 300, c.camera), 0.5);
  EXPECT_LT(pixel_distance_at_row(l, f.truth, 470, c.camera), 0.5);
  EXPECT_EQ(det->sign, 1);  // the wall is brighter than the floor
  EXPECT_NEAR(det->contrast, 140, 10);
  EXPECT_LT(std::cos(l.theta), 0);  // a left wall (README)
}

TEST(Detector, FindsTheRightWallsBoundary) {
  const WallFrame f = render_wall(kRightWall, camera_at(0, 0, -0.35));
  const LineConfig c = config(Side::right);
  const auto det = detect_boundary(view(f.image), c);
  ASSERT_TRUE(det.has_value());
  const ImageLine l = *normalized_line(det->line.A, det->line.B, det->line.C, c.camera);
  EXPECT_LT(angle_diff(l.theta, f.truth.theta), 0.005);
  EXPECT_LT(pixel_distance_at_row(l, f.truth, 300, c.camera), 0.5);
  EXPECT_GT(std::cos(l.theta), 0);
}

TEST(Detector, TheOtherSideIsNotTaken) {
  EXPECT_FALSE(detect_boundary(view(render_wall(kLeftWall, camera_at(0, 0, 0.35)).image), config(Side::right)));
  EXPECT_FALSE(detect_boundary(view(render_wall(kRightWall, camera_at(0, 0, -0.35)).image), config(Side::left)));
}

TEST(Detector, AWallDarkerThanTheFloor) {
  const WallFrame f = render_wall(wall_scene({-5, 1}, {1000, 1}, 40, 170), camera_at(0, 0, 0.35));
  const auto det = detect_boundary(view(f.image), config(Side::left));
  ASSERT_TRUE(det.has_value());
  EXPECT_EQ(det->sign, -1);
}

TEST(Detector, NothingInAnEmptyFloorOrALowContrastWall) {
  render::Scene empty;
  WallFrame f = render_wall(wall_scene({-5, 30}, {60, 30}), camera_at(0, 0, 0));
  EXPECT_FALSE(detect_boundary(view(f.image), config(Side::left)));
  f = render_wall(wall_scene({-5, 1}, {1000, 1}, 75, 60), camera_at(0, 0, 0.35));  // 15 gray levels
  EXPECT_FALSE(detect_boundary(view(f.image), config(Side::left)));
}

TEST(Detector, BadFramesThrow) {
  EXPECT_THROW(detect_boundary(GrayView(nullptr, 640, 480), config(Side::left)), std::invalid_argument);
  EXPECT_THROW(detect_boundary(GrayView(nullptr, 0, 0), config(Side::left)), std::invalid_argument);
}

TEST(Detector, SideOfLines) {
  EXPECT_TRUE(line_of_side({0, -2.5}, Side::left, 5));
  EXPECT_FALSE(line_of_side({0, -2.5}, Side::right, 5));
  EXPECT_TRUE(line_of_side({0, -0.6}, Side::right, 5));
  EXPECT_FALSE(line_of_side({0, -M_PI / 2}, Side::left, 5));   // horizontal: no side
  EXPECT_FALSE(line_of_side({0, -0.01}, Side::right, 5));      // vertical
}

}  // namespace
}  // namespace hibre::lines::test
