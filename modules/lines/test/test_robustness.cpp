// The line tracker over many views, at corners, behind an obstacle and on
// frames that hold no wall at all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "frames.hpp"
#include "lines/detector.hpp"
#include "lines/line_tracker.hpp"

namespace hibre::lines::test {
namespace {

// Length (px) of the line's part in the frame below row v0 + 10, where the
// floor shows.
double visible_length(const ImageLine& l, const Intrinsics& k) {
  const PixelLine p = pixel_line(l, k);
  const Eigen::Vector2d t(-p.B, p.A), p0(-p.A * p.C, -p.B * p.C);
  double lo = -1e9, hi = 1e9;
  auto clip = [&](double p_, double t_, double a, double b) {
    if (std::abs(t_) < 1e-12) {
      if (p_ < a || p_ > b) hi = lo - 1;
      return;
    }
    double s0 = (a - p_) / t_, s1 = (b - p_) / t_;
    if (s0 > s1) std::swap(s0, s1);
    lo = std::max(lo, s0);
    hi = std::min(hi, s1);
  };
  clip(p0.x(), t.x(), 0, 639);
  clip(p0.y(), t.y(), k.v0 + 10, 479);
  return std::max(0.0, hi - lo);
}

// Walls at 0.5 to 2 m on either side, the pan from 0.2 to 0.9 rad toward the
// wall: detected in one frame, to within 0.7 px of the projected boundary.
TEST(Robustness, DetectsAtManyDistancesAndPans) {
  double worst_px = 0;
  int views = 0;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // left, right
    for (double d : {0.5, 1.0, 1.5, 2.0}) {
      for (double pan : {0.2, 0.35, 0.6, 0.9}) {
        const render::Scene scene = wall_scene({-5, s * d}, {1000, s * d});
        const WallFrame f = render_wall(scene, camera_at(0, 0, s * pan));
        if (visible_length(f.truth, Intrinsics{}) < 80) continue;  // the camera looks past the floor's part
        LineTracker tracker(config(side == 0 ? Side::left : Side::right));
        const LineOutput out = tracker.process(view(f.image), 1.0);
        ASSERT_TRUE(out.valid) << "d " << d << " pan " << pan << " side " << side;
        EXPECT_LT(angle_diff(out.line.theta, f.truth.theta), 0.003) << "d " << d << " pan " << pan;
        for (double v : {out.far.y(), out.near.y()})
          worst_px = std::max(worst_px, pixel_distance_at_row(out.line, f.truth, v, tracker.config().camera));
        EXPECT_FALSE(out.end_visible) << "d " << d << " pan " << pan << " far " << out.far.transpose();
        ++views;
      }
    }
  }
  std::printf("%d views: worst line error %.3f px\n", views, worst_px);
  EXPECT_LT(worst_px, 0.7);
}

// An inner corner: the left wall meets a wall across the way 6 m ahead
// (same gray: no vertical edge marks the corner; the close probes' end).
TEST(Robustness, InnerCornerIsTheWallsEnd) {
  render::Scene scene = wall_scene({-5, 1}, {6, 1});
  scene.walls.push_back({{6, 1}, {6, -5}, 2.5, 200});
  LineTracker tracker(config(Side::left));
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const WallFrame f = render_wall(scene, camera_at(0.05 * i, 0, 0.35));
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    ASSERT_TRUE(out.valid) << i << " " << out.reason;
    ASSERT_TRUE(out.end_visible) << i;
    worst = std::max(worst, (out.far - *f.end_px).norm());
  }
  std::printf("inner corner: worst distance to the true corner %.2f px\n", worst);
  EXPECT_LT(worst, 3.0);
}

// An outer corner, as in sim/worlds/corridor.yaml: the wall turns left, away
// from the robot, and a far wall closes the side corridor.
TEST(Robustness, OuterCornerIsTheWallsEnd) {
  render::Scene scene = wall_scene({-5, 1}, {6, 1}, 190, 50);
  scene.walls.push_back({{6, 1}, {6, 8}, 2.5, 190});
  scene.walls.push_back({{8.4, -5}, {8.4, 8}, 2.5, 210});
  LineTracker tracker(config(Side::left));
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const WallFrame f = render_wall(scene, camera_at(0.05 * i, 0, 0.35));
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    ASSERT_TRUE(out.valid) << i << " " << out.reason;
    ASSERT_TRUE(out.end_visible) << i;
    worst = std::max(worst, (out.far - *f.end_px).norm());
  }
  std::printf("outer corner: worst distance to the true corner %.2f px\n", worst);
  EXPECT_LT(worst, 2.0);
}

// A dark cylinder (an obstacle) between the camera and the boundary hides a
// part of it: the boundary goes on behind it, no end is seen, no loss.
TEST(Robustness, AnObstacleInFrontIsNoEnd) {
  render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  scene.cylinders.push_back({{4.0, 0.6}, 0.15, 1.0, 90});
  LineTracker tracker(config(Side::left));
  int losses = 0;
  for (int i = 0; i < 20; ++i) {
    const WallFrame f = render_wall(scene, camera_at(0.05 * i, 0, 0.35));
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    if (out.lost_this_frame) ++losses;
    ASSERT_TRUE(out.valid) << i << " " << out.reason;
    EXPECT_FALSE(out.end_visible) << i << " far " << out.far.transpose();
    EXPECT_LT(angle_diff(out.line.theta, f.truth.theta), 0.003) << i;
  }
  EXPECT_EQ(losses, 0);
}

// Frames with no wall: noise, black, white, a checkerboard, stripes. Nothing
// is detected and nothing throws.
TEST(Robustness, FramesWithoutAWall) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> gray(0, 255);
  render::Image8 img(640, 480);
  LineTracker tracker(config(Side::left));
  double t = 0;
  for (int kind = 0; kind < 5; ++kind) {
    for (int v = 0; v < img.height; ++v)
      for (int u = 0; u < img.width; ++u)
        img.at(u, v) = static_cast<uint8_t>(kind == 0   ? gray(rng)
                                            : kind == 1 ? 0
                                            : kind == 2 ? 255
                                            : kind == 3 ? (((u / 16) + (v / 16)) % 2) * 255
                                                        : ((u / 7) % 2) * 200);
    LineOutput out;
    EXPECT_NO_THROW(out = tracker.process(view(img), t += 0.04)) << kind;
    EXPECT_FALSE(out.valid) << kind;
  }
  // Tiny and odd-sized frames.
  for (int w : {1, 2, 7}) {
    render::Image8 small(w, w, 128);
    EXPECT_NO_THROW(tracker.process(view(small), t += 0.04));
  }
}

}  // namespace
}  // namespace hibre::lines::test

namespace hibre::lines::test {
namespace {

// sim/worlds/corridor.yaml's walls (faces of its 0.1 m thick walls): the
// left wall, the right wall, the far wall and the corner's inner wall are
// all in view; TrackLine's side picks the wall along the robot.
TEST(Robustness, TheCorridorsWallsEachOnItsSide) {
  render::Scene scene = wall_scene({-1, 1.15}, {9.6, 1.15}, 190, 50);  // left
  scene.walls.push_back({{-1, -1.15}, {12, -1.15}, 2.5, 210});          // right
  scene.walls.push_back({{11.95, -1.2}, {11.95, 8}, 2.5, 210});         // far
  scene.walls.push_back({{9.55, 1.2}, {9.55, 8}, 2.5, 190});            // the corner's
  for (double x : {0.0, 2.0, 4.0, 6.0}) {
    for (double pan : {0.3, 0.5}) {
      {
        const WallFrame f = render_wall(scene, camera_at(x, 0, pan));  // truth: walls[0], the left one
        LineTracker tracker(config(Side::left));
        const LineOutput out = tracker.process(view(f.image), 1.0);
        ASSERT_TRUE(out.valid) << "x " << x << " pan " << pan;
        EXPECT_LT(angle_diff(out.line.theta, f.truth.theta), 0.003) << "x " << x << " pan " << pan;
        EXPECT_LT(pixel_distance_at_row(out.line, f.truth, out.near.y(), Intrinsics{}), 0.7) << "x " << x;
      }
      {
        render::Scene right = scene;
        std::swap(right.walls[0], right.walls[1]);  // truth: the right wall
        const WallFrame f = render_wall(right, camera_at(x, 0, -pan));
        LineTracker tracker(config(Side::right));
        const LineOutput out = tracker.process(view(f.image), 1.0);
        ASSERT_TRUE(out.valid) << "x " << x << " pan " << -pan;
        EXPECT_LT(angle_diff(out.line.theta, f.truth.theta), 0.003) << "x " << x << " pan " << -pan;
      }
    }
  }
}

}  // namespace
}  // namespace hibre::lines::test
