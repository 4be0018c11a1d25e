#pragma once
// BARN's reference path length L, as the benchmark computes it: an A* path
// through the grid's configuration space for the Jackal, from the first
// column to the last, then run.py's length of start -> path -> goal.
//
// As BARN's generator (jackal-map-creation, gen_world_ca.py): a cell is free
// for the robot's centre when no obstacle lies within 2 cells of it (a 5 x 5
// window; cells beyond the grid count as free), moves are 8-connected and a
// diagonal move may not squeeze between two blocked cells. BARN picks the
// path's first and last rows at random; here A* picks the ones that make the
// whole start-to-goal length shortest, so L comes out at most BARN's.
// run.py maps path cell (r, c) to x = 0.15 r - 4.575, y = 0.15 c + 5.075:
// one cell lower in both axes than the cylinders' own centres
// (world/barn.hpp). That offset is BARN's and is kept, so that L compares.
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "world/barn.hpp"

namespace hibre::barn {

inline constexpr int kRobotRadiusCells = 2;

using Cells = std::array<std::array<bool, world::kBarnSize>, world::kBarnSize>;

// The configuration space: true where the robot's centre may not be.
Cells configuration_space(const world::BarnGrid& grid, int radius_cells = kRobotRadiusCells);

struct ReferencePath {
  std::vector<std::pair<int, int>> cells;  // (row, column), column 0 to 29
  double length = 0;                       // L (m), start and goal legs included
};

// The shortest reference path, or nothing when the C-space has no path from
// the first column to the last.
std::optional<ReferencePath> reference_path(const world::BarnGrid& grid, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal);

// run.py's position of path cell (r, c) (see above).
Eigen::Vector2d path_cell_position(int r, int c);

}  // namespace hibre::barn
