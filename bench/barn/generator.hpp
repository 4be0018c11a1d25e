#pragma once
// New BARN worlds by BARN's own rules (jackal-map-creation, gen_world_ca.py),
// so that results can be checked on grids nobody tuned on:
//  1. random fill: rows 0 and 29 are walls, every other cell is occupied with
//     probability fill;
//  2. smoothing, `smoothing` times (all cells at once): a cell with >= 5
//     occupied neighbours of its 8 becomes occupied, one with <= 1 empty
//     (beyond the top and bottom rows, neighbours count as walls);
//  3. a world is kept only if the robot can cross it: in the configuration
//     space (reference_path.hpp), the largest 4-connected free region touching
//     the first column is the one touching the last, and A* finds a path.
// Draws come from a 32-bit mt19937 turned into doubles by hand, so that a
// seed gives the same worlds with every standard library.
#include <cstdint>
#include <string>
#include <vector>

#include "world/barn.hpp"

namespace hibre::barn {

struct GeneratorConfig {
  // Each world draws its fill in this range: BARN did not publish its 300
  // worlds' parameters; this range gives occupancies spread like theirs.
  double fill_min = 0.20, fill_max = 0.42;
  int smoothing_min = 2, smoothing_max = 4;  // and its number of smoothing passes
  uint32_t seed = 1;
  int max_attempts_per_world = 1000;
};
void validate(const GeneratorConfig& c);  // std::invalid_argument naming the field

// One candidate grid (steps 1-2), whether or not it is crossable.
world::BarnGrid cellular_automaton(double fill, int smoothing, uint32_t seed);
// Step 3.
bool crossable(const world::BarnGrid& grid);

// `count` crossable worlds, indexed 0..count-1. Throws std::runtime_error
// when a world needs more than max_attempts_per_world candidates.
std::vector<world::BarnGrid> generate(const GeneratorConfig& c, int count);

// In barn_grids_300.txt's format ("# world i" then 30 rows of 0/1).
void write_grids(const std::string& path, const std::vector<world::BarnGrid>& grids);

}  // namespace hibre::barn
