#include "barn/generator.hpp"

#include <fstream>
#include <random>
#include <stdexcept>

#include "barn/protocol.hpp"
#include "barn/reference_path.hpp"

namespace hibre::barn {

namespace {
constexpr int kN = world::kBarnSize;

double uniform(std::mt19937& rng) { return (rng() >> 8) * (1.0 / 16777216.0); }  // [0, 1), 24 bits

int occupied_neighbours(const world::BarnGrid& g, int r, int c) {
  int n = 0;
  for (int i = r - 1; i <= r + 1; ++i) {
    for (int j = c - 1; j <= c + 1; ++j) {
      if (i == r && j == c) continue;
      if (i < 0 || i >= kN) {
        ++n;  // beyond the top or bottom wall: wall
      } else if (j >= 0 && j < kN) {
        n += g.occupied[i][j];
      }
    }
  }
  return n;
}

// Largest 4-connected free region of the C-space touching column `col`, as a mask.
Cells largest_region(const Cells& blocked, int col) {
  Cells best{};
  int best_size = 0;
  for (int r0 = 0; r0 < kN; ++r0) {
    if (blocked[r0][col]) continue;
    Cells region{};
    std::vector<std::pair<int, int>> stack = {{r0, col}};
    region[r0][col] = true;
    int size = 0;
    while (!stack.empty()) {
      const auto [r, c] = stack.back();
      stack.pop_back();
      ++size;
      const int dr[] = {1, -1, 0, 0}, dc[] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int i = r + dr[k], j = c + dc[k];
        if (i < 0 || i >= kN || j < 0 || j >= kN || blocked[i][j] || region[i][j]) continue;
        region[i][j] = true;
        stack.push_back({i, j});
      }
    }
    if (size > best_size) best_size = size, best = region;
  }
  return best;
}
}  // namespace

void validate(const GeneratorConfig& c) {
  if (!(c.fill_min >= 0 && c.fill_min <= c.fill_max && c.fill_max <= 1))
    throw std::invalid_argument("barn generator: need 0 <= fill_min <= fill_max <= 1");
  if (!(c.smoothing_min >= 0 && c.smoothing_min <= c.smoothing_max && c.smoothing_max <= 20))
    throw std::invalid_argument("barn generator: need 0 <= smoothing_min <= smoothing_max <= 20");
  if (c.max_attempts_per_world < 1) throw std::invalid_argument("barn generator: max_attempts_per_world >= 1");
}

world::BarnGrid cellular_automaton(double fill, int smoothing, uint32_t seed) {
  std::mt19937 rng(seed);
  world::BarnGrid g;
  for (int r = 0; r < kN; ++r) {
    for (int c = 0; c < kN; ++c) g.occupied[r][c] = r == 0 || r == kN - 1 || uniform(rng) < fill;
  }
  for (int s = 0; s < smoothing; ++s) {
    world::BarnGrid next = g;
    for (int r = 0; r < kN; ++r) {
      for (int c = 0; c < kN; ++c) {
        const int n = occupied_neighbours(g, r, c);
        if (n >= 5) {
          next.occupied[r][c] = true;
        } else if (n <= 1) {
          next.occupied[r][c] = false;
        }
      }
    }
    g = next;
  }
  return g;
}

bool crossable(const world::BarnGrid& grid) {
  const Cells blocked = configuration_space(grid);
  const Cells left = largest_region(blocked, 0), right = largest_region(blocked, kN - 1);
  bool shared = false;
  for (int r = 0; r < kN && !shared; ++r) {
    for (int c = 0; c < kN; ++c) {
      if (left[r][c] && right[r][c]) {
        shared = true;
        break;
      }
    }
  }
  const Protocol p;
  return shared && reference_path(grid, p.start, p.goal).has_value();
}

std::vector<world::BarnGrid> generate(const GeneratorConfig& c, int count) {
  validate(c);
  std::mt19937 rng(c.seed);
  std::vector<world::BarnGrid> out;
  for (int i = 0; i < count; ++i) {
    bool found = false;
    for (int attempt = 0; attempt < c.max_attempts_per_world && !found; ++attempt) {
      const double fill = c.fill_min + (c.fill_max - c.fill_min) * uniform(rng);
      const int smoothing = c.smoothing_min + static_cast<int>(rng() % static_cast<uint32_t>(c.smoothing_max - c.smoothing_min + 1));
      world::BarnGrid g = cellular_automaton(fill, smoothing, rng());
      if (!crossable(g)) continue;
      g.index = i;
      out.push_back(g);
      found = true;
    }
    if (!found)
      throw std::runtime_error("barn generator: no crossable world in " + std::to_string(c.max_attempts_per_world) +
                               " attempts (fill too high?)");
  }
  return out;
}

void write_grids(const std::string& path, const std::vector<world::BarnGrid>& grids) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  for (const auto& g : grids) {
    out << "# world " << g.index << "\n";
    for (const auto& row : g.occupied) {
      for (bool b : row) out << (b ? '1' : '0');
      out << "\n";
    }
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace hibre::barn
