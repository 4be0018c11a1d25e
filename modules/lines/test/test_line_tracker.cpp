// The line tracker on rendered sequences: detection, tracking along an
// approach, accuracy against the projected boundary, noise, the wall's end,
// loss and re-detection, bad frames.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include <gtest/gtest.h>

#include "frames.hpp"
#include "lines/line_tracker.hpp"

namespace hibre::lines::test {
namespace {

// The floor point (X right, Z forward) seen at a pixel by the level camera
// of these frames, kCameraHeight above the floor: Z = h / y, X = x Z.
std::optional<Eigen::Vector2d> floor_point_at_pixel(const Eigen::Vector2d& px, const Intrinsics& k) {
  const double x = (px.x() - k.u0) / k.px, y = (px.y() - k.v0) / k.py;
  if (!(y > 0)) return std::nullopt;
  return Eigen::Vector2d(x * kCameraHeight / y, kCameraHeight / y);
}

// The worst distance (px) between two lines over the rows where the boundary shows.
double line_error_px(const ImageLine& a, const ImageLine& b, const LineOutput& out, const Intrinsics& k) {
  double worst = 0;
  for (double v : {out.far.y(), out.near.y()}) worst = std::max(worst, pixel_distance_at_row(a, b, v, k));
  return worst;
}

TEST(LineTracker, DetectsThenTracksAlongAnApproach) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  LineTracker tracker(config(Side::left));
  double worst_px = 0, worst_theta = 0;
  int detections = 0;
  for (int i = 0; i <= 60; ++i) {
    // The robot drives along the wall, drifting toward it, the pan turning.
    const double x = 0.05 * i, y = 0.004 * i, yaw = 0.35 + 0.002 * i;
    const WallFrame f = render_wall(scene, camera_at(x, y, yaw));
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    ASSERT_EQ(out.state, LineState::tracking) << "frame " << i << " reason " << out.reason;
    ASSERT_TRUE(out.valid);
    if (out.detected_this_frame) ++detections;
    worst_px = std::max(worst_px, line_error_px(out.line, f.truth, out, tracker.config().camera));
    worst_theta = std::max(worst_theta, angle_diff(out.line.theta, f.truth.theta));
    EXPECT_FALSE(out.end_visible) << "frame " << i;  // the wall runs on for 1 km
    EXPECT_GT(out.sites, 6);
  }
  EXPECT_EQ(detections, 1);
  std::printf("approach: worst line error %.3f px, theta %.5f rad\n", worst_px, worst_theta);
  // Hard-edged frames (sampled at pixel centres, no blur): where the line's
  // slope is a simple ratio the staircase has one phase all along, and at 45
  // degrees (frame 3) every offset of the line within 1/sqrt(2) px along its
  // normal renders the same pixels: 0.74 px at worst, 0.1-0.3 px elsewhere.
  // Blurred frames (NoisyFrames) carry that information and do better.
  EXPECT_LT(worst_px, 0.8);
  EXPECT_LT(worst_theta, 0.003);
}

TEST(LineTracker, NoisyFrames) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  LineTracker tracker(config(Side::left));
  double worst_px = 0;
  for (int i = 0; i <= 40; ++i) {
    render::RenderOptions o;
    o.noise_sigma = 10;
    o.blur_sigma = 0.8;
    o.noise_seed = 100 + static_cast<uint64_t>(i);
    const WallFrame f = render_wall(scene, camera_at(0.05 * i, 0, 0.35), o);
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    ASSERT_EQ(out.state, LineState::tracking) << "frame " << i << " reason " << out.reason;
    worst_px = std::max(worst_px, line_error_px(out.line, f.truth, out, tracker.config().camera));
    EXPECT_FALSE(out.end_visible) << "frame " << i;
  }
  std::printf("noise sigma 10: worst line error %.3f px\n", worst_px);
  EXPECT_LT(worst_px, 1.0);
}

TEST(LineTracker, TheWallsEndIsSeen) {
  // The wall ends 7 m ahead: its end shows inside the image.
  const render::Scene scene = wall_scene({-5, 1}, {7, 1});
  LineTracker tracker(config(Side::left));
  double worst = 0, worst_m = 0;
  for (int i = 0; i <= 30; ++i) {
    const WallFrame f = render_wall(scene, camera_at(0.05 * i, 0, 0.35));
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    ASSERT_EQ(out.state, LineState::tracking) << "frame " << i << " reason " << out.reason;
    ASSERT_TRUE(f.end_px.has_value());
    ASSERT_TRUE(out.end_visible) << "frame " << i << " far " << out.far.transpose() << " truth "
                                 << f.end_px->transpose();
    worst = std::max(worst, (out.far - *f.end_px).norm());
    // On the floor: the end in the camera's horizontal frame, against the
    // wall's end (7, 1) seen from the camera at (0.05 i, 0), yaw 0.35.
    const auto p = floor_point_at_pixel(out.far, tracker.config().camera);
    ASSERT_TRUE(p.has_value());
    const double dx = 7 - 0.05 * i, dy = 1;
    worst_m = std::max({worst_m, std::abs(p->y() - (dx * std::cos(0.35) + dy * std::sin(0.35))),
                        std::abs(p->x() - (dx * std::sin(0.35) - dy * std::cos(0.35)))});
  }
  std::printf("wall end: worst distance to the true corner %.2f px, %.3f m on the floor\n", worst, worst_m);
  EXPECT_LT(worst_m, 0.1);  // 7 m ahead, 1 px is 8 cm
  EXPECT_LT(worst, 3.0);
}

TEST(LineTracker, LostWhenTheWallLeavesTheViewThenRedetected) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  LineTracker tracker(config(Side::left));
  int losses = 0, detections = 0;
  std::string reason;
  double t = 0;
  auto run = [&](double yaw) {
    const WallFrame f = render_wall(scene, camera_at(0, 0, yaw));
    const LineOutput out = tracker.process(view(f.image), t += 0.04);
    if (out.lost_this_frame) {
      ++losses;
      reason = out.reason;
    }
    if (out.detected_this_frame) ++detections;
    return out;
  };
  // The pan turns right, away from the wall, and back.
  for (double yaw = 0.35; yaw > -0.6; yaw -= 0.03) run(yaw);
  EXPECT_EQ(losses, 1);
  EXPECT_FALSE(reason.empty());
  EXPECT_EQ(tracker.state(), LineState::lost);
  for (double yaw = -0.6; yaw < 0.35; yaw += 0.03) run(yaw);
  EXPECT_EQ(tracker.state(), LineState::tracking);
  EXPECT_EQ(detections, 2);
  std::printf("loss reason: %s\n", reason.c_str());
}

// A search that found nothing is not run again on the same pixels (a robot
// standing still): the same answer, without the search; new pixels are
// searched, and the wall is found when it comes back.
TEST(LineTracker, TheSameFrameIsNotSearchedTwice) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  LineTracker tracker(config(Side::left));
  const WallFrame away = render_wall(scene, camera_at(0, 0, -0.6));
  const LineOutput first = tracker.process(view(away.image), 0.1);
  ASSERT_EQ(first.state, LineState::detecting);
  EXPECT_EQ(tracker.searches(), 1);
  render::Image8 copy = away.image;  // the same pixels, elsewhere in memory
  const LineOutput again = tracker.process(view(copy), 0.2);
  EXPECT_EQ(tracker.searches(), 1);
  EXPECT_EQ(again.state, LineState::detecting);
  EXPECT_FALSE(again.valid);
  EXPECT_FALSE(again.detected_this_frame);
  copy.data[copy.data.size() / 2] ^= 1;  // one pixel differs: searched
  tracker.process(view(copy), 0.3);
  EXPECT_EQ(tracker.searches(), 2);
  const WallFrame back = render_wall(scene, camera_at(0, 0, 0.35));
  EXPECT_EQ(tracker.process(view(back.image), 0.4).state, LineState::tracking);
  EXPECT_EQ(tracker.searches(), 3);
  tracker.reset();  // forgets the frame: searched again
  tracker.process(view(away.image), 0.5);
  tracker.process(view(away.image), 0.6);
  EXPECT_EQ(tracker.searches(), 4);
}

// The pan swings by 0.1 rad a frame (1 rad/s at 10 frames/s: the line jumps
// 60 px, beyond the moving edges' range): a frame where they lose it is
// searched again at once, so the line is measured in every frame.
TEST(LineTracker, AFastPanCostsNoFrame) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  LineTracker tracker(config(Side::left));
  int losses = 0;
  for (int i = 0; i < 30; ++i) {
    const double swing[4] = {0, 0.1, 0, -0.1};
    const double yaw = 0.4 + swing[i % 4];
    const WallFrame f = render_wall(scene, camera_at(0.02 * i, 0, yaw));
    const LineOutput out = tracker.process(view(f.image), 0.1 * i);
    if (out.lost_this_frame) ++losses;
    ASSERT_TRUE(out.valid) << "frame " << i << " reason " << out.reason;
    EXPECT_EQ(out.state, LineState::tracking);
    if (out.lost_this_frame) {
      EXPECT_TRUE(out.detected_this_frame);  // the loss is reported all the same
    }
    EXPECT_LT(angle_diff(out.line.theta, f.truth.theta), 0.003) << "frame " << i;
  }
  std::printf("fast pan: %d losses in 30 frames, every frame measured\n", losses);
}

TEST(LineTracker, BadFramesChangeNothing) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1});
  LineTracker tracker(config(Side::left));
  const WallFrame f = render_wall(scene, camera_at(0, 0, 0.35));
  ASSERT_EQ(tracker.process(view(f.image), 1.0).state, LineState::tracking);
  EXPECT_THROW(tracker.process(view(f.image), 1.0), std::invalid_argument);  // same stamp
  EXPECT_THROW(tracker.process(view(f.image), NAN), std::invalid_argument);
  EXPECT_THROW(tracker.process(hibre::image_codec::GrayView(nullptr, 640, 480), 2.0), std::invalid_argument);
  EXPECT_THROW(tracker.process(hibre::image_codec::GrayView(f.image.data.data(), 640, 480, 100), 2.0), std::invalid_argument);
  EXPECT_EQ(tracker.state(), LineState::tracking);
  EXPECT_TRUE(tracker.process(view(f.image), 2.0).valid);
}

TEST(LineTracker, BadConfigThrows) {
  LineConfig c = config(Side::left);
  c.camera.px = 0;
  EXPECT_THROW(LineTracker{c}, std::invalid_argument);
  c = config(Side::left);
  c.probe.min_contrast = 0;
  EXPECT_THROW(LineTracker{c}, std::invalid_argument);
}

}  // namespace
}  // namespace hibre::lines::test

namespace hibre::lines::test {
namespace {

// A wall barely brighter than the floor (40 gray levels, min_contrast 30):
// detected and tracked all the same.
TEST(LineTracker, LowContrastWall) {
  const render::Scene scene = wall_scene({-5, 1}, {1000, 1}, 95, 55);
  LineTracker tracker(config(Side::left));
  for (int i = 0; i <= 20; ++i) {
    render::RenderOptions o;
    o.noise_sigma = 3;
    o.noise_seed = static_cast<uint64_t>(i);
    const WallFrame f = render_wall(scene, camera_at(0.05 * i, 0, 0.35), o);
    const LineOutput out = tracker.process(view(f.image), 0.04 * i);
    ASSERT_EQ(out.state, LineState::tracking) << "frame " << i << " reason " << out.reason;
    EXPECT_LT(angle_diff(out.line.theta, f.truth.theta), 0.003);
  }
}

}  // namespace
}  // namespace hibre::lines::test
