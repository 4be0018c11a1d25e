#include "avoid/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace hibre::avoid {

namespace {
// Log-odds in small integers: a hit weighs twice a pass, so that beams
// grazing a post (they cross its cell) do not erase it while others hit it.
constexpr int8_t kHit = 2, kPass = -1, kMaxOdds = 6, kMinOdds = -4;
constexpr float kBlocked = -1.0f;  // extra_ of an occupied cell: never entered
}  // namespace

void GridPlanner::start(const Vec2& centre) {
  n_ = std::max(8, static_cast<int>(std::ceil(c_.size / c_.cell)));
  origin_ = centre - Vec2(0.5 * n_ * c_.cell, 0.5 * n_ * c_.cell);
  const size_t cells = static_cast<size_t>(n_) * static_cast<size_t>(n_);
  odds_.assign(cells, 0);
  extra_.assign(cells, 0.0f);
  g_.assign(cells, 0.0f);
  parent_.assign(cells, -1);
  visit_.assign(cells, 0);
  touched_.assign(cells, 0);
  flipped_.clear();
  // The inflation's disc and its costs, once per grid.
  disc_.clear();
  const int reach = static_cast<int>(std::ceil(c_.near / c_.cell));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d = std::hypot(dx, dy) * c_.cell;
      if (d > c_.near || (dx == 0 && dy == 0)) continue;
      const double cost = d <= c_.lethal ? c_.lethal_cost
                                         : c_.near_cost * (c_.near - d) / std::max(1e-9, c_.near - c_.lethal);
      disc_.push_back({dx, dy, static_cast<float>(cost)});
    }
  stamp_ = 0;
  scan_id_ = 0;
  dirty_ = true;
  path_.clear();
  length_ = 0;
}

int GridPlanner::index(const Vec2& p) const {
  const double fx = (p.x() - origin_.x()) / c_.cell, fy = (p.y() - origin_.y()) / c_.cell;
  if (!(fx >= 0 && fy >= 0 && fx < n_ && fy < n_)) return -1;
  return static_cast<int>(fy) * n_ + static_cast<int>(fx);
}

Vec2 GridPlanner::centre_of(int i) const {
  return origin_ + Vec2((i % n_ + 0.5) * c_.cell, (i / n_ + 0.5) * c_.cell);
}

bool GridPlanner::occupied(const Vec2& p) const {
  const int i = index(p);
  return i >= 0 && odds_[static_cast<size_t>(i)] > 0;
}

void GridPlanner::mark(const Vec2& p) {
  if (!started()) start(p);
  const int i = index(p);
  if (i < 0) return;
  odds_[static_cast<size_t>(i)] = kMaxOdds;
  dirty_ = true;
}

void GridPlanner::add_scan(const robot::BasePose& odom, const ScanView& scan, const LaserMount& mount,
                           const BeamTable& beams) {
  const double c = std::cos(odom.theta), s = std::sin(odom.theta);
  const Vec2 at(odom.x + c * mount.x - s * mount.y, odom.y + s * mount.x + c * mount.y);
  if (!started()) start(Vec2(odom.x, odom.y));
  const double no_hit = scan.range_max - 1e-3;
  // Each cell changes at most once per scan, a hit before a pass: a post's
  // cell is crossed by several beams that graze it while others hit it, and
  // a cell at 2 m is crossed by six beams of a 0.5-degree scan.
  if (++scan_id_ == 0) {
    std::fill(touched_.begin(), touched_.end(), 0);
    scan_id_ = 1;
  }
  const uint8_t scan_id = scan_id_;
  // The arrays' data, once: odds_ is of a char type, which may alias anything,
  // and the compiler reloaded every member after each write to it.
  int8_t* const odds = odds_.data();
  uint8_t* const touched = touched_.data();
  const auto change = [&](int i, int by) {
    if (touched[i] == scan_id) return;
    touched[i] = scan_id;
    int8_t& o = odds[i];
    const bool was = o > 0;
    o = static_cast<int8_t>(std::clamp<int>(o + by, kMinOdds, kMaxOdds));
    if (was != (o > 0)) flipped_.push_back(i);
  };
  const auto beam = [&](int b, double* r) {
    if (scan.valid && !scan.valid[b]) return false;
    *r = scan.ranges[b];
    return *r > 0 && std::isfinite(*r);
  };
  const auto direction = [&](int b) {
    const auto k = static_cast<size_t>(b);
    return Vec2(c * beams.cos[k] - s * beams.sin[k], s * beams.cos[k] + c * beams.sin[k]);
  };
  const int n = std::min(scan.n, static_cast<int>(beams.cos.size()));
  double r = 0;
  for (int b = 0; b < n; ++b) {
    if (!beam(b, &r) || r >= no_hit || r > c_.ray_max + 1.0) continue;
    const int i = index(at + r * direction(b));
    if (i >= 0) change(i, kHit);
  }
  // Clearing is the per-scan cost (a 361-beam scan crosses ~36000 cells at
  // half-cell steps): every `stride`-th beam, so that neighbouring rays are
  // still no more than a cell apart at ray_max, in steps of one cell.
  const double spread = std::abs(scan.angle_increment) * c_.ray_max;
  const int stride = std::max(1, static_cast<int>(c_.cell / std::max(spread, 1e-9)));
  const double cell = c_.cell;
  const double first = first_step(at, scan_id);
  for (int b = 0; b < n; b += stride) {
    if (!beam(b, &r)) continue;
    const Vec2 u = direction(b);
    // Free up to a cell short of the hit: the cell before the hit's keeps
    // what other beams say of it.
    const double clear = std::min(c_.ray_max, r < no_hit ? r - c_.cell : r);
    for (double t = first; t < clear; t += cell) {
      const int i = index(at + t * u);
      if (i < 0) break;
      // A cell already at the floor stays there whatever other passes of
      // this scan do (hits came first): skipping it leaves the grid as it
      // was and spares the stamp (most cells of explored space are there).
      if (odds[i] == kMinOdds) continue;
      change(i, kPass);
    }
  }
  // The costs are brought up to date when a plan needs them; a grid that is
  // never planned on keeps no list longer than a whole inflation is worth.
  if (flipped_.size() > static_cast<size_t>(n_) * static_cast<size_t>(n_) / 16) dirty_ = true;
  if (dirty_) flipped_.clear();
}

double GridPlanner::first_step(const Vec2& at, uint8_t scan_id) const {
  // Near the laser every ray crosses the same few cells: within 1 m, a
  // third of a scan's steps fall on a few hundred cells, and in explored
  // space those are at the floor (or were hit by this scan), where a pass
  // does nothing. The square of cells around the laser's cell, ring by
  // ring, while every cell is so (and inside the grid): a step t < (rings -
  // 1) cells from the laser lands in it (its cell index is within t / cell
  // of the laser's, rounding aside), so the rays may start past there. They
  // start at the same sum of steps the loop `t += cell` reaches, so every
  // later step is the one it was.
  const int a = index(at);
  int rings = 0;
  if (a >= 0) {
    const int ax = a % n_, ay = a / n_;
    const auto idle = [&](int x, int y) {
      const auto i = static_cast<size_t>(y * n_ + x);
      return odds_[i] == kMinOdds || touched_[i] == scan_id;
    };
    constexpr int kMaxRings = 15;  // 1.4 m: ~900 cells looked at, ~2500 steps spared
    for (; rings < kMaxRings; ++rings) {
      const int h = rings;
      if (ax - h < 0 || ay - h < 0 || ax + h >= n_ || ay + h >= n_) break;
      bool all = true;
      for (int x = ax - h; x <= ax + h && all; ++x) all = idle(x, ay - h) && idle(x, ay + h);
      for (int y = ay - h + 1; y < ay + h && all; ++y) all = idle(ax - h, y) && idle(ax + h, y);
      if (!all) break;
    }
  }
  const double skip = (rings - 1) * c_.cell - 1e-6;
  double t = 0;
  while (t < skip) t += c_.cell;
  return t;
}

void GridPlanner::inflate() {
  std::fill(extra_.begin(), extra_.end(), 0.0f);
  for (int i = 0; i < n_ * n_; ++i) {
    if (odds_[static_cast<size_t>(i)] <= 0) continue;
    const int x = i % n_, y = i / n_;
    for (const auto& o : disc_) {
      const int xx = x + o.dx, yy = y + o.dy;
      if (xx < 0 || yy < 0 || xx >= n_ || yy >= n_) continue;
      float& e = extra_[static_cast<size_t>(yy * n_ + xx)];
      e = std::max(e, o.cost);
    }
  }
  for (int i = 0; i < n_ * n_; ++i)
    if (odds_[static_cast<size_t>(i)] > 0) extra_[static_cast<size_t>(i)] = kBlocked;
  flipped_.clear();
  dirty_ = false;
}

float GridPlanner::cost_at(int x, int y) const {
  // The disc is symmetric: the occupied cells whose disc covers (x, y) are
  // (x, y) minus its offsets.
  float e = 0.0f;
  for (const auto& o : disc_) {
    const int xx = x - o.dx, yy = y - o.dy;
    if (xx < 0 || yy < 0 || xx >= n_ || yy >= n_) continue;
    if (odds_[static_cast<size_t>(yy * n_ + xx)] > 0) e = std::max(e, o.cost);
  }
  return e;
}

void GridPlanner::update_costs() {
  // The cells flipped since the last update (a cell may be listed twice: each
  // pass below goes by its occupancy now). Before the first inflate() (or
  // after mark()), the next plan recomputes all.
  if (dirty_) {
    flipped_.clear();
    return;
  }
  // A cell's cost is the largest of its occupied neighbours' disc costs. A new
  // occupied cell can only raise its neighbours' costs: the max with its disc.
  for (const int i : flipped_) {
    if (odds_[static_cast<size_t>(i)] <= 0) continue;
    extra_[static_cast<size_t>(i)] = kBlocked;
    const int x = i % n_, y = i / n_;
    for (const auto& o : disc_) {
      const int xx = x + o.dx, yy = y + o.dy;
      if (xx < 0 || yy < 0 || xx >= n_ || yy >= n_) continue;
      const auto j = static_cast<size_t>(yy * n_ + xx);
      if (odds_[j] <= 0) extra_[j] = std::max(extra_[j], o.cost);
    }
  }
  // A cell freed can lower them: its own cost, and its neighbours' where it
  // may have given the largest (a cost no larger than its disc's there),
  // again from their neighbours, after the raises (they see the new cells).
  // A neighbour whose cost is larger owes it to a cell still occupied, or to
  // another freed one that recomputes it in turn.
  for (const int i : flipped_) {
    if (odds_[static_cast<size_t>(i)] > 0) continue;
    const int x = i % n_, y = i / n_;
    extra_[static_cast<size_t>(i)] = cost_at(x, y);
    for (const auto& o : disc_) {
      const int xx = x + o.dx, yy = y + o.dy;
      if (xx < 0 || yy < 0 || xx >= n_ || yy >= n_) continue;
      const auto j = static_cast<size_t>(yy * n_ + xx);
      if (odds_[j] <= 0 && extra_[j] <= o.cost) extra_[j] = cost_at(xx, yy);
    }
  }
  flipped_.clear();
}

const std::vector<float>& GridPlanner::costs() {
  if (dirty_) inflate();
  update_costs();
  return extra_;
}

bool GridPlanner::plan(const Vec2& from, const Vec2& to) {
  path_.clear();
  length_ = 0;
  if (!started()) start(from);
  const int s = index(from), t = index(to);
  if (s < 0 || t < 0) return false;
  if (dirty_) inflate();
  update_costs();
  if (++stamp_ == 0) {  // the stamps wrapped: forget every visit
    std::fill(visit_.begin(), visit_.end(), 0);
    stamp_ = 1;
  }
  const int tx = t % n_, ty = t / n_;
  const auto h = [&](int x, int y) {
    const double dx = std::abs(x - tx), dy = std::abs(y - ty);
    return static_cast<float>(c_.cell * (std::max(dx, dy) + (M_SQRT2 - 1) * std::min(dx, dy)));
  };
  // The open list: a binary heap in a vector kept between plans (no
  // allocation per plan). An entry (f, cell) is one 64-bit key, f's bits
  // above the cell's: f >= 0, and the bits of non-negative floats order as
  // the floats do, so the keys order as the pairs (f, cell) did, and the
  // cells come out in the same order, ties included, for a compare of one
  // instruction.
  auto& open = open_;
  open.clear();
  const auto later = std::greater<>();
  const auto key = [](float f, int i) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return (static_cast<uint64_t>(bits) << 32) | static_cast<uint32_t>(i);
  };
  g_[static_cast<size_t>(s)] = 0;
  parent_[static_cast<size_t>(s)] = -1;
  visit_[static_cast<size_t>(s)] = stamp_;
  open.push_back(key(h(s % n_, s / n_), s));
  const int dxs[] = {1, -1, 0, 0, 1, 1, -1, -1}, dys[] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const uint64_t top = open.back();
    open.pop_back();
    const int i = static_cast<int>(static_cast<uint32_t>(top));
    float f;
    const auto f_bits = static_cast<uint32_t>(top >> 32);
    std::memcpy(&f, &f_bits, sizeof f);
    const int x = i % n_, y = i / n_;
    const float gi = g_[static_cast<size_t>(i)];
    if (f > gi + h(x, y) + 1e-4f) continue;  // a stale entry
    if (i == t) {
      found = true;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const int xx = x + dxs[k], yy = y + dys[k];
      if (xx < 0 || yy < 0 || xx >= n_ || yy >= n_) continue;
      const int j = yy * n_ + xx;
      const float e = extra_[static_cast<size_t>(j)];
      if (e == kBlocked && j != t) continue;
      const float step = static_cast<float>(c_.cell * (k < 4 ? 1.0 : M_SQRT2));
      const float gj = gi + step * (1.0f + std::max(0.0f, e));
      if (visit_[static_cast<size_t>(j)] == stamp_ && g_[static_cast<size_t>(j)] <= gj) continue;
      visit_[static_cast<size_t>(j)] = stamp_;
      g_[static_cast<size_t>(j)] = gj;
      parent_[static_cast<size_t>(j)] = i;
      open.push_back(key(gj + h(xx, yy), j));
      std::push_heap(open.begin(), open.end(), later);
    }
  }
  if (!found) return false;
  for (int i = t; i >= 0; i = parent_[static_cast<size_t>(i)]) path_.push_back(centre_of(i));
  std::reverse(path_.begin(), path_.end());
  path_.front() = from;
  path_.back() = to;
  for (size_t i = 1; i < path_.size(); ++i) length_ += (path_[i] - path_[i - 1]).norm();
  return true;
}

namespace {
size_t nearest_index(const std::vector<Vec2>& path, const Vec2& p) {
  size_t best = 0;
  double best_d = 1e18;
  for (size_t i = 0; i < path.size(); ++i) {
    const double d = (path[i] - p).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}
}  // namespace

std::optional<Vec2> GridPlanner::carrot(const Vec2& p, double ahead) const {
  if (path_.empty()) return std::nullopt;
  size_t i = nearest_index(path_, p);
  double left = ahead;
  while (i + 1 < path_.size()) {
    const double seg = (path_[i + 1] - path_[i]).norm();
    if (seg >= left) return Vec2(path_[i] + (path_[i + 1] - path_[i]) * (left / seg));
    left -= seg;
    ++i;
  }
  return path_.back();
}

double GridPlanner::remaining(const Vec2& p) const {
  if (path_.empty()) return 0;
  size_t i = nearest_index(path_, p);
  double d = (path_[i] - p).norm();
  for (; i + 1 < path_.size(); ++i) d += (path_[i + 1] - path_[i]).norm();
  return d;
}

}  // namespace hibre::avoid
