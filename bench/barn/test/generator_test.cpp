// New worlds by BARN's rules: the automaton, the crossability filter, the file.
#include <gtest/gtest.h>

#include "barn/generator.hpp"
#include "barn/protocol.hpp"
#include "barn/reference_path.hpp"

namespace hibre::barn {
namespace {

TEST(BarnGenerator, WallRowsAndSmoothing) {
  const world::BarnGrid g = cellular_automaton(0.0, 3, 7);
  for (int c = 0; c < world::kBarnSize; ++c) {
    EXPECT_TRUE(g.occupied[0][c]);
    EXPECT_TRUE(g.occupied[29][c]);
  }
  EXPECT_EQ(g.count(), 60);  // nothing to smooth into an empty middle
  // Smoothing removes isolated cells: after it no occupied middle cell has <= 1 occupied neighbour.
  const world::BarnGrid s = cellular_automaton(0.25, 4, 3);
  for (int r = 2; r < 28; ++r) {
    for (int c = 1; c < 29; ++c) {
      if (!s.occupied[r][c]) continue;
      int n = 0;
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j) n += (i || j) && s.occupied[r + i][c + j];
      EXPECT_GE(n, 2) << r << "," << c;
    }
  }
}

TEST(BarnGenerator, DeterministicAndCrossable) {
  GeneratorConfig c;
  c.seed = 42;
  const auto a = generate(c, 5), b = generate(c, 5);
  ASSERT_EQ(a.size(), 5u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].occupied, b[i].occupied);
    EXPECT_EQ(a[i].index, static_cast<int>(i));
    EXPECT_TRUE(crossable(a[i]));
    EXPECT_TRUE(reference_path(a[i], Protocol{}.start, Protocol{}.goal));
  }
  c.seed = 43;
  EXPECT_NE(generate(c, 1)[0].occupied, a[0].occupied);
}

TEST(BarnGenerator, UncrossableWorldsAreRejected) {
  world::BarnGrid g = cellular_automaton(0.0, 0, 1);
  for (int r = 0; r < world::kBarnSize; ++r) g.occupied[r][12] = true;
  EXPECT_FALSE(crossable(g));
  GeneratorConfig full;
  full.fill_min = full.fill_max = 0.9;
  full.max_attempts_per_world = 20;
  EXPECT_THROW(generate(full, 1), std::runtime_error);
  full.fill_min = 0.5;
  full.fill_max = 0.4;
  EXPECT_THROW(validate(full), std::invalid_argument);
}

TEST(BarnGenerator, WrittenFileLoadsBack) {
  GeneratorConfig c;
  const auto grids = generate(c, 3);
  const std::string path = ::testing::TempDir() + "/generated_grids.txt";
  write_grids(path, grids);
  const auto back = world::load_barn_grids(path);
  ASSERT_EQ(back.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].index, grids[i].index);
    EXPECT_EQ(back[i].occupied, grids[i].occupied);
  }
}

}  // namespace
}  // namespace hibre::barn
