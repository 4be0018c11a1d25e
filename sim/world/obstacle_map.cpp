#include "world/obstacle_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hibre::world {

namespace {

// Shapes are listed in cells they come this close to, so that a hit point
// rounded across a cell border still finds its shape.
constexpr double kMargin = 1e-9;
constexpr int kMaxCells = 1 << 22;

// Does segment [a, b] meet the box [lo, hi]? (Liang-Barsky clipping.)
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

double circle_box_distance(const Circle& c, const Vec2& lo, const Vec2& hi) {
  const Vec2 nearest = c.centre.cwiseMax(lo).cwiseMin(hi);
  return (nearest - c.centre).norm();
}

}  // namespace

ObstacleMap::ObstacleMap(std::vector<Circle> circles, std::vector<std::vector<Vec2>> polygons,
                         double cell_size)
    : circles_(std::move(circles)), polygons_(std::move(polygons)) {
  for (std::size_t p = 0; p < polygons_.size(); ++p) {
    const auto& poly = polygons_[p];
    if (poly.size() < 3) throw std::invalid_argument("ObstacleMap: a polygon needs >= 3 vertices");
    for (std::size_t i = 0; i < poly.size(); ++i) {
      edges_.push_back({poly[i], poly[(i + 1) % poly.size()], static_cast<int>(p)});
    }
  }
  for (const auto& c : circles_) {
    if (!(c.radius > 0) || !std::isfinite(c.radius) || !c.centre.allFinite()) {
      throw std::invalid_argument("ObstacleMap: circles need a finite centre and a finite radius > 0");
    }
    max_radius_ = std::max(max_radius_, c.radius);
  }
  for (const auto& e : edges_) {
    if (!e.a.allFinite()) throw std::invalid_argument("ObstacleMap: polygon vertices must be finite");
  }
  build(cell_size);
}

int ObstacleMap::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - x0_) * inv_h_)), 0, nx_ - 1);
}

int ObstacleMap::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - y0_) * inv_h_)), 0, ny_ - 1);
}

void ObstacleMap::build(double cell_size) {
  if (circles_.empty() && edges_.empty()) return;
  Vec2 lo = Vec2::Constant(kNoHit), hi = Vec2::Constant(-kNoHit);
  for (const auto& c : circles_) {
    lo = lo.cwiseMin(c.centre - Vec2::Constant(c.radius));
    hi = hi.cwiseMax(c.centre + Vec2::Constant(c.radius));
  }
  for (const auto& e : edges_) {
    lo = lo.cwiseMin(e.a.cwiseMin(e.b));
    hi = hi.cwiseMax(e.a.cwiseMax(e.b));
  }
  lo -= Vec2::Constant(2 * kMargin);
  hi += Vec2::Constant(2 * kMargin);
  const Vec2 size = hi - lo;
  if (cell_size <= 0) {
    // About 4 cells per shape: few shapes per cell, yet few empty cells to walk.
    const double shapes = static_cast<double>(circles_.size() + edges_.size());
    cell_size = std::clamp(std::sqrt(size.x() * size.y() / (4 * shapes)), 0.05, 2.0);
  }
  // Keep the grid bounded whatever the world's extent.
  while ((size.x() / cell_size + 1) * (size.y() / cell_size + 1) > kMaxCells) cell_size *= 2;
  h_ = cell_size;
  inv_h_ = 1 / h_;
  x0_ = lo.x();
  y0_ = lo.y();
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() * inv_h_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() * inv_h_)));
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;

  auto box_of = [&](int ix, int iy, Vec2& blo, Vec2& bhi) {
    blo = Vec2(x0_ + ix * h_, y0_ + iy * h_) - Vec2::Constant(kMargin);
    bhi = Vec2(x0_ + (ix + 1) * h_, y0_ + (iy + 1) * h_) + Vec2::Constant(kMargin);
  };
  // Two passes (count, then fill) over the cells each shape touches.
  auto visit_circle_cells = [&](const Circle& c, auto&& f) {
    for (int iy = cell_y(c.centre.y() - c.radius - kMargin); iy <= cell_y(c.centre.y() + c.radius + kMargin); ++iy) {
      for (int ix = cell_x(c.centre.x() - c.radius - kMargin); ix <= cell_x(c.centre.x() + c.radius + kMargin); ++ix) {
        Vec2 blo, bhi;
        box_of(ix, iy, blo, bhi);
        if (circle_box_distance(c, blo, bhi) <= c.radius) f(iy * nx_ + ix);
      }
    }
  };
  auto visit_edge_cells = [&](const Edge& e, auto&& f) {
    const Vec2 elo = e.a.cwiseMin(e.b), ehi = e.a.cwiseMax(e.b);
    for (int iy = cell_y(elo.y() - kMargin); iy <= cell_y(ehi.y() + kMargin); ++iy) {
      for (int ix = cell_x(elo.x() - kMargin); ix <= cell_x(ehi.x() + kMargin); ++ix) {
        Vec2 blo, bhi;
        box_of(ix, iy, blo, bhi);
        if (segment_meets_box(e.a, e.b, blo, bhi)) f(iy * nx_ + ix);
      }
    }
  };

  std::vector<uint32_t> circle_count(cells + 1, 0), segment_count(cells + 1, 0);
  for (const auto& c : circles_) visit_circle_cells(c, [&](int k) { ++circle_count[k + 1]; });
  for (const auto& e : edges_) visit_edge_cells(e, [&](int k) { ++segment_count[k + 1]; });
  for (std::size_t k = 0; k < cells; ++k) {
    circle_count[k + 1] += circle_count[k];
    segment_count[k + 1] += segment_count[k];
  }
  circle_begin_ = circle_count;
  segment_begin_ = segment_count;
  cell_circles_.resize(circle_begin_.back());
  cell_circle_ids_.resize(circle_begin_.back());
  cell_segments_.resize(segment_begin_.back());
  cell_segment_edges_.resize(segment_begin_.back());
  for (std::size_t i = 0; i < circles_.size(); ++i) {
    visit_circle_cells(circles_[i], [&](int k) {
      const uint32_t slot = circle_count[k]++;
      cell_circles_[slot] = circles_[i];
      cell_circle_ids_[slot] = static_cast<uint32_t>(i);
    });
  }
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const Edge& e = edges_[i];
    visit_edge_cells(e, [&](int k) {
      const uint32_t slot = segment_count[k]++;
      cell_segments_[slot] = {e.a.x(), e.a.y(), e.b.x(), e.b.y()};
      cell_segment_edges_[slot] = static_cast<uint32_t>(i);
    });
  }
  compute_skip_distances();
  build_blocks();
}

// Two-pass chamfer transform with unit costs to the 8 neighbours: the exact
// Chebyshev distance to the nearest non-empty cell.
void ObstacleMap::compute_skip_distances() {
  constexpr int kCap = 255;
  skip_.assign(static_cast<std::size_t>(nx_) * ny_, kCap);
  auto at = [&](int ix, int iy) -> uint8_t& { return skip_[iy * nx_ + ix]; };
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const int c = iy * nx_ + ix;
      if (circle_begin_[c] != circle_begin_[c + 1] || segment_begin_[c] != segment_begin_[c + 1]) at(ix, iy) = 0;
    }
  }
  auto relax = [&](int ix, int iy, int jx, int jy) {
    if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) return;
    at(ix, iy) = static_cast<uint8_t>(std::min<int>(at(ix, iy), at(jx, jy) + 1));
  };
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      relax(ix, iy, ix - 1, iy);
      relax(ix, iy, ix - 1, iy - 1);
      relax(ix, iy, ix, iy - 1);
      relax(ix, iy, ix + 1, iy - 1);
    }
  }
  for (int iy = ny_ - 1; iy >= 0; --iy) {
    for (int ix = nx_ - 1; ix >= 0; --ix) {
      relax(ix, iy, ix + 1, iy);
      relax(ix, iy, ix + 1, iy + 1);
      relax(ix, iy, ix, iy + 1);
      relax(ix, iy, ix - 1, iy + 1);
    }
  }
}

void ObstacleMap::build_blocks() {
  // About 0.6 m: large enough to hide several shapes behind one test, small
  // enough that a block's bounding circle stays tight.
  block_cells_ = std::max(1, static_cast<int>(std::lround(0.6 / h_)));
  bx_ = (nx_ + block_cells_ - 1) / block_cells_;
  by_ = (ny_ + block_cells_ - 1) / block_cells_;
  blocks_.assign(static_cast<std::size_t>(bx_) * by_, Block{});
  const double side = block_cells_ * h_;
  for (int by = 0; by < by_; ++by) {
    for (int bx = 0; bx < bx_; ++bx) {
      Block& b = blocks_[by * bx_ + bx];
      b.centre = Vec2(x0_ + (bx + 0.5) * side, y0_ + (by + 0.5) * side);
      b.radius = side * std::sqrt(0.5) + max_radius_ + 1e-6;
    }
  }
  auto block_of_cell = [&](int cell) { return (cell / nx_ / block_cells_) * bx_ + (cell % nx_) / block_cells_; };
  // Circles: in the block of their centre's cell. Edges: in every block one
  // of their cells is in, once per block.
  std::vector<std::vector<uint32_t>> circles(blocks_.size()), edges(blocks_.size());
  for (std::size_t i = 0; i < circles_.size(); ++i) {
    const int cell = cell_y(circles_[i].centre.y()) * nx_ + cell_x(circles_[i].centre.x());
    circles[block_of_cell(cell)].push_back(static_cast<uint32_t>(i));
  }
  for (int cell = 0; cell < nx_ * ny_; ++cell) {
    auto& list = edges[block_of_cell(cell)];
    for (uint32_t k = segment_begin_[cell]; k < segment_begin_[cell + 1]; ++k) list.push_back(cell_segment_edges_[k]);
  }
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    std::sort(edges[b].begin(), edges[b].end());
    edges[b].erase(std::unique(edges[b].begin(), edges[b].end()), edges[b].end());
    blocks_[b].circle_begin = static_cast<uint32_t>(block_circles_.size());
    block_circles_.insert(block_circles_.end(), circles[b].begin(), circles[b].end());
    blocks_[b].circle_end = static_cast<uint32_t>(block_circles_.size());
    blocks_[b].edge_begin = static_cast<uint32_t>(block_edges_.size());
    block_edges_.insert(block_edges_.end(), edges[b].begin(), edges[b].end());
    blocks_[b].edge_end = static_cast<uint32_t>(block_edges_.size());
  }
  for (uint32_t i : block_circles_) {
    block_cx_.push_back(circles_[i].centre.x());
    block_cy_.push_back(circles_[i].centre.y());
    block_cr_.push_back(circles_[i].radius);
  }
}

double ObstacleMap::raycast_brute_force(const Vec2& o, const Vec2& d, double max_range) const {
  double best = kNoHit;
  for (const auto& c : circles_) best = std::min(best, ray_circle(o, d, c));
  for (const auto& e : edges_) best = std::min(best, ray_segment(o, d, e.a, e.b));
  return best <= max_range ? best : kNoHit;
}

double ObstacleMap::raycast(const Vec2& o, const Vec2& d, double max_range) const {
  if (nx_ == 0) return kNoHit;
  // Clip the ray to the grid's box: no shape lies outside it.
  double t_lo = 0, t_hi = max_range;
  const double x1 = x0_ + nx_ * h_, y1 = y0_ + ny_ * h_;
  const double lo[2] = {x0_, y0_}, hi[2] = {x1, y1};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return kNoHit;
      continue;
    }
    double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t_lo = std::max(t_lo, ta);
    t_hi = std::min(t_hi, tb);
  }
  if (t_lo > t_hi) return kNoHit;

  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inv_dx = d.x() != 0 ? 1 / d.x() : kNoHit;
  const double inv_dy = d.y() != 0 ? 1 / d.y() : kNoHit;
  const double dtx = d.x() != 0 ? h_ * std::abs(inv_dx) : kNoHit;
  const double dty = d.y() != 0 ? h_ * std::abs(inv_dy) : kNoHit;
  const Circle* circles = cell_circles_.data();
  const GridSegment* segments = cell_segments_.data();
  double best = kNoHit;
  double t = t_lo;
  while (t <= t_hi) {
    // (Re)start the cell walk at the point of parameter t.
    int ix = cell_x(o.x() + t * d.x()), iy = cell_y(o.y() + t * d.y());
    double tx = d.x() == 0 ? kNoHit : (x0_ + (ix + (sx > 0)) * h_ - o.x()) * inv_dx;
    double ty = d.y() == 0 ? kNoHit : (y0_ + (iy + (sy > 0)) * h_ - o.y()) * inv_dy;
    bool restart = false;
    while (!restart) {
      const int c = iy * nx_ + ix;
      const int free_cells = skip_[c];
      if (free_cells >= 2) {
        t += (free_cells - 1) * h_;
        restart = true;
        continue;
      }
      const double t_exit = std::min(tx, ty);
      if (free_cells == 0) {
        for (uint32_t k = circle_begin_[c], e = circle_begin_[c + 1]; k < e; ++k) {
          best = std::min(best, ray_circle(o, d, circles[k]));
        }
        for (uint32_t k = segment_begin_[c], e = segment_begin_[c + 1]; k < e; ++k) {
          const GridSegment& s = segments[k];
          best = std::min(best, ray_segment(o, d, Vec2(s.ax, s.ay), Vec2(s.bx, s.by)));
        }
        // Any closer hit would lie in a cell already visited.
        if (best <= t_exit) return best <= max_range ? best : kNoHit;
      }
      if (t_exit > t_hi) return best <= max_range ? best : kNoHit;
      if (tx < ty) {
        ix += sx;
        if (ix < 0 || ix >= nx_) return best <= max_range ? best : kNoHit;
        t = tx;
        tx += dtx;
      } else {
        iy += sy;
        if (iy < 0 || iy >= ny_) return best <= max_range ? best : kNoHit;
        t = ty;
        ty += dty;
      }
    }
  }
  return best <= max_range ? best : kNoHit;
}

}  // namespace hibre::world
