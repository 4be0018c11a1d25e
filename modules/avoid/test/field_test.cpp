// The repulsive field against hand-computed cases, open distances, and the
// footprint sweep.
#include <gtest/gtest.h>

#include <cmath>

#include "avoid/field.hpp"
#include "scan_builder.hpp"

namespace hibre::avoid {
namespace {

robot::Footprint disc(double r) {
  robot::Footprint f;
  f.radius = r;
  return f;
}

Config config() {
  Config c;
  c.influence_distance = 1.0;
  c.gain = 0.01;
  c.force_max = 100;  // no cap in the hand-computed cases
  return c;
}

// FIRAS gradient magnitude at d with d0 = 1: eta (1/d - 1) / d^2.
double firas(double d) { return 0.01 * (1 / d - 1) / (d * d); }

TEST(AvoidField, SinglePointAheadPushesStraightBack) {
  const Outline o(disc(0.2));
  const Repulsion r = repulsion({{1.0, 0.0}}, o, config());
  EXPECT_TRUE(r.any);
  EXPECT_NEAR(r.nearest, 0.8, 1e-12);
  EXPECT_NEAR(r.nearest_bearing, 0, 1e-12);
  EXPECT_NEAR(r.force.x(), -firas(0.8), 1e-12);  // 0.01 * 0.25 / 0.64
  EXPECT_NEAR(r.force.y(), 0, 1e-12);
}

TEST(AvoidField, PointsBesideWeighHalfAndBehindNothing) {
  const Outline o(disc(0.2));
  // Khatib-Chatila weighting (1 + cos(bearing)) / 2 for a robot moving forward.
  const Repulsion left = repulsion({{0.0, 0.7}}, o, config());
  EXPECT_NEAR(left.force.x(), 0, 1e-12);
  EXPECT_NEAR(left.force.y(), -0.5 * firas(0.5), 1e-12);  // pushed to the right
  const Repulsion right = repulsion({{0.0, -0.7}}, o, config());
  EXPECT_NEAR(right.force.y(), 0.5 * firas(0.5), 1e-12);
  const Repulsion behind = repulsion({{-0.7, 0.0}}, o, config());
  EXPECT_TRUE(behind.any);  // within the influence distance, yet no push
  EXPECT_NEAR(behind.force.norm(), 0, 1e-12);
  // Backing up (motion pi), behind is ahead.
  const Repulsion back = repulsion({{-0.7, 0.0}}, o, config(), M_PI);
  EXPECT_NEAR(back.force.x(), firas(0.5), 1e-12);
}

TEST(AvoidField, BeyondTheInfluenceDistanceNothing) {
  const Repulsion r = repulsion({{1.3, 0.0}}, Outline(disc(0.2)), config());
  EXPECT_FALSE(r.any);
  EXPECT_TRUE(r.seen);
  EXPECT_NEAR(r.nearest, 1.1, 1e-12);
  EXPECT_EQ(r.force.norm(), 0);
}

TEST(AvoidField, TwoSymmetricPointsCancelSidewaysTheLocalMinimum) {
  // Two posts ahead, left and right: the lateral pushes cancel exactly and the
  // field alone only pushes back: the potential's local minimum in front of a gap.
  const Outline o(disc(0.2));
  const Repulsion r = repulsion({{0.8, 0.6}, {0.8, -0.6}}, o, config());
  const double d = 1.0 - 0.2, w = 0.5 * (1 + 0.8);  // |p| = 1, cos(bearing) = 0.8
  EXPECT_NEAR(r.force.y(), 0, 1e-12);
  EXPECT_NEAR(r.force.x(), -2 * w * firas(d) * 0.8, 1e-12);
}

TEST(AvoidField, AWallCountsOncePerSectorWhateverTheResolution) {
  const Outline o(disc(0.2));
  auto force_of = [&](int beams) {
    test::ScanBuilder s(beams);
    s.wall_across(0.7);
    std::vector<Vec2> pts;
    scan_points(s.view(), {}, pts);
    return repulsion(pts, o, config()).force;
  };
  const Vec2 coarse = force_of(361), fine = force_of(1441);
  EXPECT_LT(coarse.x(), 0);
  // Symmetric but for beams on sector boundaries, which float rounding assigns either way.
  EXPECT_LT(std::abs(coarse.y()), 0.01 * std::abs(coarse.x()));
  // Four times the beams, nearly the same force (not four times it).
  EXPECT_NEAR(fine.x() / coarse.x(), 1.0, 0.05);
}

TEST(AvoidField, CorridorPushesBackToTheMiddle) {
  const Outline o(disc(0.2));
  auto lateral = [&](double y) {
    test::ScanBuilder s;
    s.wall_along(0.6 - y).wall_along(-0.6 - y);
    std::vector<Vec2> pts;
    scan_points(s.view(), {}, pts);
    return repulsion(pts, o, config()).force.y();
  };
  EXPECT_LT(lateral(0.1), 0);  // nearer the left wall: pushed right
  EXPECT_LT(std::abs(lateral(0)), 0.05 * std::abs(lateral(0.1)));  // in the middle, ~nothing
  EXPECT_GT(lateral(-0.1), 0);
  EXPECT_LT(lateral(0.2), lateral(0.1));  // harder the nearer
}

TEST(AvoidField, ForceIsCapped) {
  Config c = config();
  c.force_max = 0.5;
  const Repulsion r = repulsion({{0.21, 0.0}}, Outline(disc(0.2)), c);
  EXPECT_NEAR(r.force.norm(), 0.5, 1e-12);
}

TEST(AvoidField, OpenDistancesOfADisc) {
  std::vector<double> open;
  open_distances({{2.0, 0.0}}, 0.25, 72, 3.0, open);
  EXPECT_NEAR(open[static_cast<size_t>(direction_index(0, 72))], 1.75, 1e-12);
  // 5 degrees off: the disc's edge meets the point at along - sqrt(R^2 - across^2).
  const double a = 5 * M_PI / 180, along = 2 * std::cos(a), across = 2 * std::sin(a);
  EXPECT_NEAR(open[static_cast<size_t>(direction_index(a, 72))], along - std::sqrt(0.0625 - across * across),
              1e-12);
  EXPECT_EQ(open[static_cast<size_t>(direction_index(M_PI / 2, 72))], 3.0);
  EXPECT_EQ(open[static_cast<size_t>(direction_index(M_PI, 72))], 3.0);
}

TEST(AvoidField, TimeToContactAlongTheArc) {
  robot::Footprint f;
  f.polygon = {{-0.25, -0.2}, {0.25, -0.2}, {0.25, 0.2}, {-0.25, 0.2}};
  const Outline o(f);
  // Front at 0.25, margin 0.05: touches the post at 1 m after 0.7 s at 1 m/s.
  EXPECT_NEAR(time_to_contact({{1.0, 0.0}}, o, 1.0, 0.0, 0.05, 2.0), 0.7, 0.05 + 1e-9);
  EXPECT_GT(time_to_contact({{1.0, 0.0}}, o, -1.0, 0.0, 0.05, 2.0), 2.0);  // backing away
  // Turning in place: a post 0.05 m ahead of the front edge is hit by a front corner.
  EXPECT_LT(time_to_contact({{0.3, 0.0}}, o, 0.0, -2.0, 0.02, 1.0), 1.0);
  EXPECT_EQ(time_to_contact({{0.2, 0.21}}, o, 0.0, 0.0, 0.02, 1.0), 0.0);  // already within margin
}

TEST(AvoidField, WithinTheMarginOnlyAMotionThatGainsClearanceIsSafe) {
  robot::Footprint f;
  f.polygon = {{-0.25, -0.2}, {0.25, -0.2}, {0.25, 0.2}, {-0.25, 0.2}};
  const Outline o(f);
  // A post 1 cm off the front edge, margin 5 cm: wedged. Ahead and still are
  // refused at once; backing away and turning the front corner off it are
  // safe (the way out); a turn that swings the corner into it is not.
  const std::vector<Vec2> post = {{0.26, 0.15}};
  EXPECT_EQ(time_to_contact(post, o, 0.2, 0.0, 0.05, 1.0), 0.0);
  EXPECT_EQ(time_to_contact(post, o, 0.0, 0.0, 0.05, 1.0), 0.0);
  EXPECT_GT(time_to_contact(post, o, -0.2, 0.0, 0.05, 1.0), 1.0);
  // On the spot (margin 3 cm): turning right swings the front edge into it
  // (refused at once); turning left takes the edge away from it at first,
  // and is safe until the edge's other half comes round to within the margin
  // (0.52 rad to the edge's middle, 0.39 rad on: about 0.9 s at 1 rad/s).
  EXPECT_EQ(time_to_contact(post, o, 0.0, -1.0, 0.03, 1.0), 0.0);
  EXPECT_GT(time_to_contact(post, o, 0.0, 1.0, 0.03, 0.5), 0.5);
  const double later = time_to_contact(post, o, 0.0, 1.0, 0.03, 1.5);
  EXPECT_GT(later, 0.8);
  EXPECT_LT(later, 1.0);
  // A point inside the footprint (a noisy beam) blocks what goes deeper.
  const std::vector<Vec2> inside = {{0.2, 0.0}};
  EXPECT_LT(time_to_contact(inside, o, 0.2, 0.0, 0.05, 1.0), 1.0);
  EXPECT_GT(time_to_contact(inside, o, -0.2, 0.0, 0.05, 1.0), 1.0);
  // signed_distance: negative inside, the depth to the nearest edge.
  EXPECT_NEAR(o.signed_distance({0.2, 0.0}), -0.05, 1e-12);
  EXPECT_NEAR(o.signed_distance({0.3, 0.0}), 0.05, 1e-12);
}

}  // namespace
}  // namespace hibre::avoid
