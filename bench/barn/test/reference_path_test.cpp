// BARN's reference path: the configuration space, A*, and L against BARN's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "barn/protocol.hpp"
#include "barn/reference_path.hpp"

namespace hibre::barn {
namespace {

const std::string kData = HIBRE_BARN_DATA_DIR;

world::BarnGrid walls_only() {
  world::BarnGrid g;
  for (int c = 0; c < world::kBarnSize; ++c) g.occupied[0][c] = g.occupied[29][c] = true;
  return g;
}

TEST(BarnReferencePath, ConfigurationSpaceGrowsObstaclesByTwoCells) {
  world::BarnGrid g = walls_only();
  g.occupied[15][15] = true;
  const Cells b = configuration_space(g);
  EXPECT_TRUE(b[13][13]);
  EXPECT_TRUE(b[17][17]);
  EXPECT_FALSE(b[12][15]);
  EXPECT_FALSE(b[15][18]);
  EXPECT_TRUE(b[2][5]);   // within 2 of the wall row 0
  EXPECT_FALSE(b[3][5]);
}

TEST(BarnReferencePath, EmptyWorldIsTheStraightLineThroughRunPysCells) {
  const Protocol p;
  const auto path = reference_path(walls_only(), p.start, p.goal);
  ASSERT_TRUE(path);
  // Row r with x = 0.15 r - 4.575 nearest -2.25 is r = 15.5: rows 15 and 16 are
  // 0.075 m off; the straight run costs 29 cells plus the two legs.
  const Eigen::Vector2d first = path_cell_position(path->cells.front().first, 0);
  const double expected = (first - p.start).norm() + 29 * 0.15 +
                          (path_cell_position(path->cells.front().first, 29) - p.goal).norm();
  EXPECT_NEAR(path->length, expected, 1e-9);
  EXPECT_EQ(path->cells.size(), 30u);
  EXPECT_NEAR(path->length, 10.0, 0.01);
}

TEST(BarnReferencePath, BlockedWorldHasNoPath) {
  world::BarnGrid g = walls_only();
  for (int r = 0; r < world::kBarnSize; ++r) g.occupied[r][10] = true;
  EXPECT_FALSE(reference_path(g, Protocol{}.start, Protocol{}.goal));
}

TEST(BarnReferencePath, AgreesWithBarnsLengths) {
  const Protocol p = load_protocol(kData + "/barn_meta.json");
  const auto grids = world::load_barn_grids(kData + "/barn_grids_300.txt");
  std::vector<double> ratio;
  for (const auto& g : grids) {
    const auto path = reference_path(g, p.start, p.goal);
    ASSERT_TRUE(path) << "world " << g.index;  // every BARN world is crossable for the Jackal
    ratio.push_back(path->length / p.path_length[static_cast<size_t>(g.index)]);
    // Ours takes the best first and last rows, BARN's random ones (and its A*
    // adds a cost near walls): never longer than BARN's.
    EXPECT_LE(ratio.back(), 1.0 + 1e-3) << "world " << g.index;
  }
  std::sort(ratio.begin(), ratio.end());
  // Measured: median 0.93, min 0.78 (the rows BARN drew far from the start line).
  EXPECT_GT(ratio[ratio.size() / 2], 0.88);
  EXPECT_GT(ratio.front(), 0.7);
}

}  // namespace
}  // namespace hibre::barn
