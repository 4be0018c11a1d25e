#include "barn/reference_path.hpp"

#include <cmath>
#include <queue>

namespace hibre::barn {

namespace {
constexpr int kN = world::kBarnSize;
bool inside(int r, int c) { return r >= 0 && r < kN && c >= 0 && c < kN; }
}  // namespace

Cells configuration_space(const world::BarnGrid& grid, int radius) {
  Cells blocked{};
  for (int r = 0; r < kN; ++r) {
    for (int c = 0; c < kN; ++c) {
      for (int i = r - radius; i <= r + radius && !blocked[r][c]; ++i) {
        for (int j = c - radius; j <= c + radius; ++j) {
          if (inside(i, j) && grid.occupied[i][j]) {
            blocked[r][c] = true;
            break;
          }
        }
      }
    }
  }
  return blocked;
}

Eigen::Vector2d path_cell_position(int r, int c) { return {0.15 * r - 4.575, 0.15 * c + 5.075}; }

std::optional<ReferencePath> reference_path(const world::BarnGrid& grid, const Eigen::Vector2d& start,
                                            const Eigen::Vector2d& goal) {
  const Cells blocked = configuration_space(grid);
  // A* over the cells plus a final node, the goal. Costs in metres; the
  // first column's cells start at their distance from the start point, the
  // last column's join the goal at their distance to it. The heuristic (the
  // straight distance to the goal) never overestimates.
  constexpr int kGoal = kN * kN;
  std::vector<double> g(kGoal + 1, INFINITY);
  std::vector<int> parent(kGoal + 1, -1);
  std::vector<bool> closed(kGoal + 1, false);
  using Item = std::pair<double, int>;  // (f, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto h = [&](int node) { return node == kGoal ? 0.0 : (path_cell_position(node / kN, node % kN) - goal).norm(); };
  for (int r = 0; r < kN; ++r) {
    if (blocked[r][0]) continue;
    const int node = r * kN;
    g[node] = (path_cell_position(r, 0) - start).norm();
    open.push({g[node] + h(node), node});
  }
  while (!open.empty()) {
    const auto [f, node] = open.top();
    open.pop();
    if (closed[node]) continue;
    closed[node] = true;
    if (node == kGoal) break;
    const int r = node / kN, c = node % kN;
    auto relax = [&](int next, double cost) {
      if (g[node] + cost < g[next]) {
        g[next] = g[node] + cost;
        parent[next] = node;
        open.push({g[next] + h(next), next});
      }
    };
    if (c == kN - 1) relax(kGoal, (path_cell_position(r, c) - goal).norm());
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || !inside(r + dr, c + dc) || blocked[r + dr][c + dc]) continue;
        // No squeezing diagonally between two blocked cells (BARN's rule).
        if (dr != 0 && dc != 0 && blocked[r + dr][c] && blocked[r][c + dc]) continue;
        relax((r + dr) * kN + c + dc, 0.15 * std::hypot(dr, dc));
      }
    }
  }
  if (!closed[kGoal]) return std::nullopt;
  ReferencePath p;
  p.length = g[kGoal];
  for (int n = parent[kGoal]; n >= 0; n = parent[n]) p.cells.insert(p.cells.begin(), {n / kN, n % kN});
  return p;
}

}  // namespace hibre::barn
