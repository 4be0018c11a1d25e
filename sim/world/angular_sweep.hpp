#pragma once
// Casts a whole fan of rays from one origin (a laser scan) at once.
//
// Why not one grid walk per beam: in a dense BARN world a beam crosses ~8 grid
// cells and a scan repeats that 361 times, ~10x too slow for 100,000 scans/s.
// All beams of a scan share their origin, so instead each shape is mapped to
// the few beams that can meet it (its angular interval, from a fast atan2),
// and a beam skips a shape when it already has a hit nearer than the shape's
// nearest point (occlusion). The grid's blocks (~0.6 m) are visited near to
// far within the laser's range, and a block whose bounding circle is hidden
// on all its beams is skipped whole, without looking at its shapes: in a dense
// BARN world two thirds of the shapes in front of the laser are hidden. Only
// the surviving (shape, beam) pairs run the exact ray test, the very function
// the brute-force raycast calls, so the ranges equal brute force's exactly.
#include <cstdint>
#include <utility>
#include <vector>

#include "world/obstacle_map.hpp"

namespace hibre::world {

// Beams k = 0 .. beams-1 at world angle first_angle + k * step, directions
// dirs[k] (unit vectors, which may differ from (cos, sin) of that angle by
// rounding only).
struct Fan {
  Vec2 origin{0, 0};
  double first_angle = 0;
  double step = 0;
  int beams = 0;
  const Vec2* dirs = nullptr;
  double max_range = 8;
};

// atan2 with an absolute error below 2e-8 rad (Abramowitz & Stegun 4.4.49),
// about 5x cheaper than std::atan2. Result in [-pi, pi].
double fast_atan2(double y, double x);

class AngularSweep {
 public:
  // ranges[k] = map.raycast(origin, dirs[k], max_range) for every beam, bit for bit.
  void cast(const ObstacleMap& map, const Fan& fan, double* ranges);

 private:
  struct Near {
    double near;      // lower bound of any hit distance in the block
    double inv_dist;  // 1 / distance from the origin to the block's centre
    uint32_t block;
  };
  template <class F>
  void for_each_beam_range(double lo, double hi, F f) const;
  bool hidden(double lo, double hi, double threshold);
  template <class Ray>
  void test_beams(int k0, int k1, double near, const Ray& ray);
  void cast_block_circles(uint32_t begin, uint32_t end);
  void cast_edge(uint32_t i);

  // The cast in progress.
  const ObstacleMap* map_ = nullptr;
  const Fan* fan_ = nullptr;
  int n_ = 0;
  double first_ = 0, step_ = 1, inv_step_ = 1, span_ = 0;
  Vec2 mid_{1, 0};
  bool half_plane_ = false;

  std::vector<Near> near_, ordered_;
  std::vector<uint32_t> bucket_start_;
  std::vector<double> best_;
  std::vector<double> group_max_;  // upper bounds of best_ over groups of kGroup beams
  std::vector<double> near_of_, angle_of_, ratio_of_;  // a block's circles, from one vectorized pass
  std::vector<uint32_t> edge_stamp_;
  uint32_t stamp_ = 0;
};

}  // namespace hibre::world
