#pragma once
// All obstacles of a world as 2D shapes (circles and solid polygons, walls
// included as rectangles), indexed by a uniform grid so that a laser ray only
// tests the shapes in the cells it crosses.
//
// Why the grid is fast: each cell also stores its Chebyshev distance (in
// cells) to the nearest non-empty cell. A ray in a cell at distance k >= 2 can
// jump (k - 1) cell sizes at once, since every point within that radius lies
// in empty cells; near obstacles it walks cell by cell (Amanatides-Woo). The
// result is exactly the brute-force answer: both call the same shape
// functions, and every shape is listed in every cell it touches (with a 1e-9 m
// margin against rounding at cell borders).
#include <cstdint>
#include <vector>

#include "world/shapes.hpp"

namespace hibre::world {

class ObstacleMap {
 public:
  // cell_size <= 0 picks one from the obstacles' density. Polygons must be
  // simple, circles of positive radius (the world file loader checks both).
  ObstacleMap(std::vector<Circle> circles, std::vector<std::vector<Vec2>> polygons,
              double cell_size = 0);

  // Distance to the first obstacle boundary along o + t d (d unit), t in
  // [0, max_range]; kNoHit if none. See shapes.hpp for rays starting inside.
  double raycast(const Vec2& o, const Vec2& d, double max_range) const;
  // The same by testing every shape: the oracle of the tests and the benchmark's anchor.
  double raycast_brute_force(const Vec2& o, const Vec2& d, double max_range) const;

  struct Edge {
    Vec2 a, b;
    int polygon;
  };
  const std::vector<Circle>& circles() const { return circles_; }
  const std::vector<std::vector<Vec2>>& polygons() const { return polygons_; }
  const std::vector<Edge>& edges() const { return edges_; }  // every polygon's edges, in order
  double max_circle_radius() const { return max_radius_; }

  // The grid's coarse level: blocks of about 0.6 m (a whole number of cells),
  // with which the AngularSweep skips whole groups of hidden shapes at once.
  struct Block {
    Vec2 centre{0, 0};  // of the block's square
    double radius = 0;  // a circle of this radius about centre holds every shape part listed here
    uint32_t circle_begin = 0, circle_end = 0;  // block_circles(): circles centred in the block
    uint32_t edge_begin = 0, edge_end = 0;      // block_edges(): edges crossing the block's cells
  };
  const std::vector<Block>& blocks() const { return blocks_; }
  const std::vector<uint32_t>& block_circles() const { return block_circles_; }
  // The same circles' centres and radii as flat arrays (for vectorized loops).
  const std::vector<double>& block_circle_x() const { return block_cx_; }
  const std::vector<double>& block_circle_y() const { return block_cy_; }
  const std::vector<double>& block_circle_r() const { return block_cr_; }
  const std::vector<uint32_t>& block_edges() const { return block_edges_; }
  // Visits the indices of the blocks overlapping the box [lo, hi].
  template <class F>
  void for_each_block_in_box(const Vec2& lo, const Vec2& hi, F on_block) const;

  // Visits the ids of the circles and of the polygons having an edge in the
  // cells that overlap the box [lo, hi] (an id may come more than once).
  template <class OnCircle, class OnPolygon>
  void for_each_near(const Vec2& lo, const Vec2& hi, OnCircle on_circle, OnPolygon on_polygon) const;

  double cell_size() const { return h_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  std::size_t listed_circles() const { return cell_circles_.size(); }  // with repeats across cells

 private:
  struct GridSegment {
    double ax, ay, bx, by;
  };
  int cell_x(double x) const;
  int cell_y(double y) const;
  void build(double cell_size);
  void compute_skip_distances();
  void build_blocks();

  std::vector<Circle> circles_;
  std::vector<std::vector<Vec2>> polygons_;
  std::vector<Edge> edges_;
  double max_radius_ = 0;

  // Grid: cell (ix, iy) covers [x0 + ix h, x0 + (ix+1) h) x [...], index iy * nx + ix.
  double x0_ = 0, y0_ = 0, h_ = 1, inv_h_ = 1;
  int nx_ = 0, ny_ = 0;
  // Cell contents in CSR layout; the shapes are copied in so that a ray reads
  // one contiguous run per cell.
  std::vector<uint32_t> circle_begin_, segment_begin_;  // size nx*ny + 1
  std::vector<Circle> cell_circles_;
  std::vector<uint32_t> cell_circle_ids_;
  std::vector<GridSegment> cell_segments_;
  std::vector<uint32_t> cell_segment_edges_;
  int block_cells_ = 1, bx_ = 0, by_ = 0;  // block side in cells; blocks along x, y
  std::vector<Block> blocks_;
  std::vector<uint32_t> block_circles_, block_edges_;
  std::vector<double> block_cx_, block_cy_, block_cr_;
  std::vector<uint8_t> skip_;  // Chebyshev distance to the nearest non-empty cell, capped
};

template <class OnCircle, class OnPolygon>
void ObstacleMap::for_each_near(const Vec2& lo, const Vec2& hi, OnCircle on_circle,
                                OnPolygon on_polygon) const {
  if (nx_ == 0) return;
  const int ix0 = cell_x(lo.x()), ix1 = cell_x(hi.x());
  const int iy0 = cell_y(lo.y()), iy1 = cell_y(hi.y());
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const int c = iy * nx_ + ix;
      for (uint32_t k = circle_begin_[c]; k < circle_begin_[c + 1]; ++k) on_circle(cell_circle_ids_[k]);
      for (uint32_t k = segment_begin_[c]; k < segment_begin_[c + 1]; ++k) {
        on_polygon(static_cast<uint32_t>(edges_[cell_segment_edges_[k]].polygon));
      }
    }
  }
}

template <class F>
void ObstacleMap::for_each_block_in_box(const Vec2& lo, const Vec2& hi, F on_block) const {
  if (nx_ == 0) return;
  const int bx0 = cell_x(lo.x()) / block_cells_, bx1 = cell_x(hi.x()) / block_cells_;
  const int by0 = cell_y(lo.y()) / block_cells_, by1 = cell_y(hi.y()) / block_cells_;
  for (int by = by0; by <= by1; ++by) {
    for (int bx = bx0; bx <= bx1; ++bx) on_block(static_cast<uint32_t>(by * bx_ + bx));
  }
}

}  // namespace hibre::world
