// Full-frame detection of the target in rendered rooms, with distractors,
// and the corner ordering.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "tracker/detector.hpp"
#include "frames.hpp"
#include "render/scene_builders.hpp"

namespace hibre::tracker {
namespace {

Eigen::Isometry3d rolled(Eigen::Isometry3d T, double a) {
  T.linear() = T.linear() * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

TEST(OrderCorners, TopLeftClockwiseForRotatedSquares) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-0.7, 0.7), pos(50, 600), size(10, 100);
  for (int n = 0; n < 200; ++n) {
    const double a = angle(rng), s = size(rng);
    const Eigen::Vector2d c(pos(rng), pos(rng));
    const Eigen::Rotation2Dd R(a);
    // Expected order on screen (v down): TL, TR, BR, BL.
    const std::array<Eigen::Vector2d, 4> expected{c + R * Eigen::Vector2d(-s, -s), c + R * Eigen::Vector2d(s, -s),
                                                  c + R * Eigen::Vector2d(s, s), c + R * Eigen::Vector2d(-s, s)};
    std::array<int, 4> perm{0, 1, 2, 3};
    std::shuffle(perm.begin(), perm.end(), rng);
    std::array<Eigen::Vector2d, 4> shuffled;
    for (int k = 0; k < 4; ++k) shuffled[k] = expected[perm[k]];
    const auto order = order_corners(shuffled);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(shuffled[order[k]], expected[k]) << "angle " << a;
  }
}

TEST(ConvexQuad, AcceptsConvexRejectsCrossedAndFlat) {
  EXPECT_TRUE(is_convex_quad({Eigen::Vector2d(0, 0), {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_TRUE(is_convex_quad({Eigen::Vector2d(0, 0), {0, 1}, {1, 1}, {1, 0}}));
  EXPECT_FALSE(is_convex_quad({Eigen::Vector2d(0, 0), {1, 1}, {1, 0}, {0, 1}}));    // bow-tie
  EXPECT_FALSE(is_convex_quad({Eigen::Vector2d(0, 0), {1, 0}, {2, 0}, {1, 1}}));    // flat corner
  EXPECT_FALSE(is_convex_quad({Eigen::Vector2d(0, 0), {4, 0}, {1, 1}, {0, 4}}));    // dart
}

void expect_detected(const test::TruthFrame& f, const char* what) {
  TargetDetector detector(DetectorConfig{});
  const auto d = detector.detect(test::view(f.image));
  ASSERT_TRUE(d) << what << ": " << detector.last_candidates().size() << " candidates";
  for (size_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(f.truth[k]);
    EXPECT_LT((d->dots[k].centroid - *f.truth[k]).norm(), 0.5) << what << " dot " << k;
  }
}

TEST(Detector, FindsAndOrdersTheTargetFromManyViews) {
  const render::Scene s = render::typical_room();
  expect_detected(test::render_frame(s, render::camera_looking({5, 3, 1}, 0.0)), "3 m frontal");
  expect_detected(test::render_frame(s, render::camera_looking({1.5, 2.5, 0.8}, 0.05)), "6.5 m");
  expect_detected(test::render_frame(s, render::camera_looking({7.0, 3.2, 1.1}, -0.1, 0.1)), "1 m");
  expect_detected(test::render_frame(s, render::camera_looking({6.5, 4.8, 1.0}, -0.87)), "oblique 50 deg");
  expect_detected(test::render_frame(s, rolled(render::camera_looking({5.5, 2.6, 0.7}, 0.2, -0.1), 0.3)), "rolled");
  render::RenderOptions noisy;
  noisy.noise_sigma = 6;
  noisy.blur_sigma = 0.8;
  expect_detected(test::render_frame(s, render::camera_looking({4.5, 3.3, 1.0}, 0.1), noisy), "noise and blur");
}

TEST(Detector, IgnoresDistractors) {
  render::Scene s = render::typical_room();
  // A plate with 2 dots, one with 3 in a line, one with a big dot, dark
  // cylinders and the floor: none of them is a 4-dot target.
  render::Plate two = render::four_dot_plate(render::plate_facing({7.995, 2.2, 1.0}, {-1, 0, 0}));
  two.dots.resize(2);
  render::Plate line = render::four_dot_plate(render::plate_facing({7.995, 3.8, 1.0}, {-1, 0, 0}));
  for (size_t k = 0; k < 3; ++k) line.dots[k].centre = Eigen::Vector2d(-0.12 + 0.12 * k, 0);
  line.dots.resize(3);
  render::Plate big = render::four_dot_plate(render::plate_facing({7.995, 3.0, 1.8}, {-1, 0, 0}));
  big.dots.resize(1);
  big.dots[0].centre.setZero();
  big.dots[0].radius = 0.08;
  s.plates.insert(s.plates.end(), {two, line, big});
  expect_detected(test::render_frame(s, render::camera_looking({3.5, 3, 1.2}, 0.0)), "with distractors");
}

TEST(Detector, NothingWithoutAWholeTarget) {
  render::Scene s = render::typical_room();
  TargetDetector detector(DetectorConfig{});
  // The target's left column of dots out of the image.
  auto f = test::render_frame(s, render::camera_looking({5, 3.0, 1}, -0.49));
  ASSERT_TRUE(f.truth[1] && f.truth[1]->x() > 0 && f.truth[1]->x() < 639);
  ASSERT_TRUE(f.truth[0] && f.truth[0]->x() < 0);
  EXPECT_FALSE(detector.detect(test::view(f.image)));
  // Three dots only; no dots at all.
  render::Image8 img;
  s.plates[0].dots.pop_back();
  render::render(s, render::camera_looking({5, 3, 1}, 0.0), render::Intrinsics{}, {}, img);
  EXPECT_FALSE(detector.detect(test::view(img)));
  s.plates[0].dots.clear();
  render::render(s, render::camera_looking({5, 3, 1}, 0.0), render::Intrinsics{}, {}, img);
  EXPECT_FALSE(detector.detect(test::view(img)));
}

TEST(Detector, OtsuThresholdWorksToo) {
  DetectorConfig c;
  c.threshold = 0;
  TargetDetector detector(c);
  const render::Scene s = render::typical_room();
  const auto f = test::render_frame(s, render::camera_looking({5, 3, 1}, 0.0));
  const auto d = detector.detect(test::view(f.image));
  ASSERT_TRUE(d);
  EXPECT_GT(d->threshold, 20);
  EXPECT_LT(d->threshold, 240);
  for (size_t k = 0; k < 4; ++k) EXPECT_LT((d->dots[k].centroid - *f.truth[k]).norm(), 0.5);
}

}  // namespace
}  // namespace hibre::tracker
