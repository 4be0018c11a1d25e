#pragma once
// BARN worlds (Perille et al. 2020) as occupancy grids, in the format of
// ../shared/bench/barn (a copy ships in sim/worlds/barn): one "# world i" line,
// then 30 rows of 30 cells, '1' = a cylinder of radius 0.075 m centred in the
// cell; row r is at x = -4.425 + 0.15 r, column c at y = 5.175 + 0.15 c.
#include <array>
#include <string>
#include <vector>

#include "world/shapes.hpp"

namespace hibre::world {

inline constexpr int kBarnSize = 30;
inline constexpr double kBarnCell = 0.15;
inline constexpr double kBarnRadius = 0.075;

struct BarnGrid {
  int index = 0;
  std::array<std::array<bool, kBarnSize>, kBarnSize> occupied{};  // [row][column]
  int count() const;
};

// Reads world `index` from a grids file; errors are strict_yaml::Error naming
// the file and line (missing world, short row, a character other than 0/1).
BarnGrid load_barn_grid(const std::string& path, int index);
// All worlds of a grids file, in file order.
std::vector<BarnGrid> load_barn_grids(const std::string& path);

// Centres of the occupied cells' cylinders.
std::vector<Vec2> barn_cylinder_centres(const BarnGrid& grid);

// The containment cylinders of the BARN protocol (barn_meta.json,
// "containment"): radius 0.075 every 0.15 m at y = 0.075 for x in
// [-4.425, -0.075] (the back wall), and at x = -4.425 and x = -0.075 for y in
// [0.225, 5.025] (the corridor's sides, up to the grid).
std::vector<Vec2> barn_containment_centres();

}  // namespace hibre::world
