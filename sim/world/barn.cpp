#include "world/barn.hpp"

#include <cmath>
#include <fstream>

#include "strict_yaml/error.hpp"

namespace hibre::world {

using strict_yaml::Error;

int BarnGrid::count() const {
  int n = 0;
  for (const auto& row : occupied) {
    for (bool b : row) n += b;
  }
  return n;
}

std::vector<BarnGrid> load_barn_grids(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error({path, 0, 0}, "cannot open BARN grids file");
  std::vector<BarnGrid> grids;
  std::string line;
  int line_no = 0, row = kBarnSize;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("# world", 0) == 0) {
      if (row != kBarnSize) throw Error({path, line_no, 0}, "world header before the previous world's 30 rows");
      BarnGrid g;
      try {
        g.index = std::stoi(line.substr(7));
      } catch (const std::exception&) {
        throw Error({path, line_no, 0}, "expected '# world <index>'");
      }
      grids.push_back(g);
      row = 0;
      continue;
    }
    if (line.empty()) continue;
    if (row >= kBarnSize) throw Error({path, line_no, 0}, "row outside a world (a missing '# world i' line?)");
    if (line.size() != kBarnSize) {
      throw Error({path, line_no, 0}, "a row needs 30 cells, got " + std::to_string(line.size()));
    }
    for (int c = 0; c < kBarnSize; ++c) {
      if (line[c] != '0' && line[c] != '1') {
        throw Error({path, line_no, 0}, std::string("cells are '0' or '1', got '") + line[c] + "'");
      }
      grids.back().occupied[row][c] = line[c] == '1';
    }
    ++row;
  }
  if (row != kBarnSize) throw Error({path, line_no, 0}, "the last world has fewer than 30 rows");
  return grids;
}

BarnGrid load_barn_grid(const std::string& path, int index) {
  for (const auto& g : load_barn_grids(path)) {
    if (g.index == index) return g;
  }
  throw Error({path, 0, 0}, "no BARN world " + std::to_string(index) + " in this file");
}

std::vector<Vec2> barn_cylinder_centres(const BarnGrid& grid) {
  std::vector<Vec2> out;
  for (int r = 0; r < kBarnSize; ++r) {
    for (int c = 0; c < kBarnSize; ++c) {
      if (grid.occupied[r][c]) out.emplace_back(-4.425 + kBarnCell * r, 5.175 + kBarnCell * c);
    }
  }
  return out;
}

std::vector<Vec2> barn_containment_centres() {
  std::vector<Vec2> out;
  const int along_back = static_cast<int>(std::lround((4.425 - 0.075) / kBarnCell));  // 29 steps
  for (int i = 0; i <= along_back; ++i) out.emplace_back(-4.425 + kBarnCell * i, 0.075);
  const int along_sides = static_cast<int>(std::lround((5.025 - 0.225) / kBarnCell));  // 32 steps
  for (double x : {-4.425, -0.075}) {
    for (int i = 0; i <= along_sides; ++i) out.emplace_back(x, 0.225 + kBarnCell * i);
  }
  return out;
}

}  // namespace hibre::world
