// Blob measurement on rendered dots: sub-pixel centroids against the pinhole
// projection, shape and border flags.
#include <gtest/gtest.h>

#include "tracker/blob_finder.hpp"
#include "frames.hpp"
#include "render/scene_builders.hpp"

namespace hibre::tracker {
namespace {

render::Scene plate_only(double dot_radius = 0.02) {
  render::Scene s;
  s.plates.push_back(render::four_dot_plate(render::plate_facing({0, 0, 1}, {-1, 0, 0}), 0.4, 0.2, dot_radius));
  return s;
}

PixelRect around(const Eigen::Vector2d& p, int half) {
  const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
  return {u - half, v - half, u + half, v + half};
}

TEST(BlobFinder, SubPixelCentroidsOfRenderedDots) {
  const render::Scene s = plate_only();
  BlobFinder finder;
  double worst = 0;
  for (int i = 0; i < 10; ++i) {  // sub-pixel steps of the camera
    const auto f = test::render_frame(s, render::camera_looking({-1.5, 0.00017 * i, 1.0 + 0.00011 * i}, 0.0));
    for (const auto& t : f.truth) {
      const auto& blobs = finder.find(test::view(f.image), around(*t, 20), 130, 3);
      ASSERT_EQ(blobs.size(), 1u);
      const Blob& b = blobs[0];
      worst = std::max(worst, (b.centroid - *t).norm());
      EXPECT_NEAR(b.fill_ratio, 1.0, 0.1);
      EXPECT_DOUBLE_EQ(b.enclosure, 1.0);
      EXPECT_NEAR(b.bright, 240, 0.5);
      EXPECT_LE(b.dark, 25);
      // A disk of 0.02 m at 1.5 m and 600 px: radius 8 px.
      EXPECT_NEAR(b.radius(), 8.0, 0.5);
      EXPECT_FALSE(b.touches_image_border);
      EXPECT_FALSE(b.touches_window_border);
    }
  }
  EXPECT_LT(worst, 0.05);
}

TEST(BlobFinder, SeveralBlobsLargestFirstAndBorders) {
  render::Scene s = plate_only();
  s.plates[0].dots[3].radius = 0.03;  // top-left seen upright
  const auto f = test::render_frame(s, render::camera_looking({-1.5, 0, 1.0}, 0.0));
  BlobFinder finder;
  const Eigen::Vector2d mid = (*f.truth[0] + *f.truth[1]) / 2;  // top pair
  const auto& blobs = finder.find(test::view(f.image), around(mid, 70), 130, 3);
  ASSERT_GE(blobs.size(), 2u);
  EXPECT_GT(blobs[0].pixel_count, blobs[1].pixel_count);
  EXPECT_LT((blobs[0].centroid - *f.truth[0]).norm(), 0.1);
  EXPECT_LT((blobs[1].centroid - *f.truth[1]).norm(), 0.1);

  // A window smaller than the dot: flagged, so that the tracker does not trust it.
  const auto& cut = finder.find(test::view(f.image), around(*f.truth[1], 4), 130, 3);
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_TRUE(cut[0].touches_window_border);

  // Windows partly or wholly outside the frame are clipped.
  EXPECT_NO_THROW(finder.find(test::view(f.image), {-50, -50, 10, 10}, 130, 3));
  EXPECT_TRUE(finder.find(test::view(f.image), {700, 500, 800, 600}, 130, 3).empty());
}

TEST(BlobFinder, DotCutByTheImageBorder) {
  const render::Scene s = plate_only();
  // Top-right dot straddling the right border.
  Eigen::Isometry3d T = render::camera_looking({-1.5, 0, 1.0}, 0.0);
  const auto f0 = test::render_frame(s, T);
  // u grows with the camera's y here (its x axis is -y_world), 400 px/m at 1.5 m:
  // put the dot's centre on the last column.
  T.translation().y() += (639.0 - f0.truth[1]->x()) / 400.0;
  const auto f = test::render_frame(s, T);
  BlobFinder finder;
  const auto& blobs = finder.find(test::view(f.image), around(*f.truth[1], 25), 130, 3);
  ASSERT_FALSE(blobs.empty());
  EXPECT_TRUE(blobs[0].touches_image_border);
}

}  // namespace
}  // namespace hibre::tracker
