// Frames with nothing to track, bad frames and stamps, bad configuration.
#include <random>

#include <gtest/gtest.h>

#include "frames.hpp"
#include "render/scene_builders.hpp"
#include "tracker/tracker.hpp"

namespace hibre::tracker {
namespace {

void expect_nothing(TargetTracker& tracker, const std::vector<uint8_t>& pixels, int w, int h, double& t) {
  for (int i = 0; i < 3; ++i) {
    const TrackerOutput o = tracker.process(GrayView(pixels.data(), w, h), t += 0.04);
    EXPECT_NE(o.state, TrackerState::tracking);
    EXPECT_FALSE(o.cog_valid);
    for (const TrackedPoint& p : o.points) {
      EXPECT_FALSE(p.valid);
      EXPECT_EQ(p.quality, 0.0);
    }
  }
}

TEST(Robustness, FramesWithoutATarget) {
  TargetTracker tracker(test::default_config());
  double t = 0;
  expect_nothing(tracker, std::vector<uint8_t>(640 * 480, 0), 640, 480, t);    // black
  expect_nothing(tracker, std::vector<uint8_t>(640 * 480, 255), 640, 480, t);  // white
  expect_nothing(tracker, std::vector<uint8_t>(640 * 480, 128), 640, 480, t);  // gray
  std::mt19937 rng(1);
  std::vector<uint8_t> noise(640 * 480);
  for (auto& p : noise) p = static_cast<uint8_t>(rng());
  expect_nothing(tracker, noise, 640, 480, t);
  std::vector<uint8_t> checker(640 * 480);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) checker[static_cast<size_t>(v * 640 + u)] = ((u / 8 + v / 8) % 2) ? 240 : 20;
  expect_nothing(tracker, checker, 640, 480, t);
  expect_nothing(tracker, std::vector<uint8_t>(1, 0), 1, 1, t);   // tiny
  expect_nothing(tracker, std::vector<uint8_t>(7 * 3, 9), 7, 3, t);
  EXPECT_EQ(tracker.state(), TrackerState::detecting);
}

TEST(Robustness, LosesOnBlankFramesAndComesBack) {
  const render::Scene s = render::typical_room();
  const auto f = test::render_frame(s, render::camera_looking({5, 3, 1}, 0.02));
  TargetTracker tracker(test::default_config());
  double t = 0;
  ASSERT_EQ(tracker.process(test::view(f.image), t).state, TrackerState::tracking);
  const std::vector<uint8_t> white(640 * 480, 255);
  const TrackerOutput lost = tracker.process(GrayView(white.data(), 640, 480), t += 0.04);
  EXPECT_TRUE(lost.lost_this_frame);
  EXPECT_EQ(lost.state, TrackerState::lost);
  EXPECT_EQ(lost.points[0].status, PointStatus::not_found);
  const TrackerOutput back = tracker.process(test::view(f.image), t += 0.04);
  EXPECT_TRUE(back.detected_this_frame);
  EXPECT_EQ(back.state, TrackerState::tracking);
  EXPECT_EQ(back.detections, 2u);
  tracker.reset();
  EXPECT_EQ(tracker.state(), TrackerState::detecting);
  EXPECT_EQ(tracker.process(test::view(f.image), 0).detections, 1u);  // stamps start again after reset
}

TEST(Robustness, StridedFramesAreRead) {
  const render::Scene s = render::typical_room();
  const auto f = test::render_frame(s, render::camera_looking({5, 3, 1}, 0.02));
  std::vector<uint8_t> padded(static_cast<size_t>(700 * 480), 255);
  for (int v = 0; v < 480; ++v)
    std::copy(f.image.row(v), f.image.row(v) + 640, padded.begin() + static_cast<long>(v) * 700);
  TargetTracker tracker(test::default_config());
  const TrackerOutput o = tracker.process(GrayView(padded.data(), 640, 480, 700), 0);
  ASSERT_EQ(o.state, TrackerState::tracking);
  for (size_t k = 0; k < 4; ++k) EXPECT_LT((o.points[k].pixel - *f.truth[k]).norm(), 0.5);
}

TEST(Robustness, BadFramesAndStampsThrowAndChangeNothing) {
  const render::Scene s = render::typical_room();
  const auto f = test::render_frame(s, render::camera_looking({5, 3, 1}, 0.02));
  TargetTracker tracker(test::default_config());
  ASSERT_EQ(tracker.process(test::view(f.image), 1.0).state, TrackerState::tracking);
  const std::vector<uint8_t> px(16, 0);
  auto message = [&](const GrayView& v, double stamp) -> std::string {
    try {
      tracker.process(v, stamp);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(GrayView(px.data(), 0, 0), 2.0).find("empty"), std::string::npos);
  EXPECT_NE(message(GrayView(nullptr, 4, 4), 2.0).find("no pixel data"), std::string::npos);
  EXPECT_NE(message(GrayView(px.data(), 4, 4, 2), 2.0).find("stride"), std::string::npos);
  EXPECT_NE(message(test::view(f.image), NAN).find("stamp"), std::string::npos);
  EXPECT_NE(message(test::view(f.image), 1.0).find("does not follow"), std::string::npos);
  EXPECT_NE(message(test::view(f.image), 0.5).find("does not follow"), std::string::npos);
  const TrackerOutput o = tracker.process(test::view(f.image), 1.04);
  EXPECT_EQ(o.state, TrackerState::tracking);
  EXPECT_EQ(o.detections, 1u);
}

TEST(Robustness, BadConfigNamesTheField) {
  auto message = [](TrackerConfig c) -> std::string {
    try {
      TargetTracker t(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  TrackerConfig c = test::default_config();
  c.camera.px = 0;
  EXPECT_NE(message(c).find("camera.px"), std::string::npos);
  c = test::default_config();
  c.detector.threshold = 300;
  EXPECT_NE(message(c).find("detector.threshold"), std::string::npos);
  c = test::default_config();
  c.measurement_sigma = NAN;
  EXPECT_NE(message(c).find("measurement_sigma"), std::string::npos);
  c = test::default_config();
  c.max_area_change = 1;
  EXPECT_NE(message(c).find("max_area_change"), std::string::npos);
  EXPECT_EQ(message(test::default_config()), "");
}

}  // namespace
}  // namespace hibre::tracker
