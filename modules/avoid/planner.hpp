#pragma once
// A memory of free space and a planner over it, for AVOID's goal mode.
//
// Why: a reactive field only knows what the laser sees now (and a short
// memory of points). In BARN's start room and in a U that faces the goal it
// follows walls and shuttles along the clutter's face, because nothing tells
// it which way round was already tried. A local occupancy grid in the
// odometry frame, built from the scans (free along each beam, occupied at its
// hit), remembers both; A* over it toward the goal gives the heading to pull
// along (a point `carrot` metres down the path). The reactive layer (the
// field, VFH+'s open headings, the swept-footprint check) still keeps the body
// clear: the grid only chooses the way. Unknown cells count as free (the
// optimistic rule of frontier planners), so the plan tries what it has not
// seen before what it has seen to be shut.
//
// Pure: plain data in, plain data out, no clock; the caller says when to plan.
#include <cstdint>
#include <optional>
#include <vector>

#include "avoid/points.hpp"
#include "robot/kinematics.hpp"

namespace hibre::avoid {

struct PlannerConfig {
  double cell = 0.1;        // m
  double size = 24.0;       // m: the grid's side, centred where the robot first planned
  double ray_max = 5.0;     // m: beams clear cells no farther than this (far beams graze posts)
  double lethal = 0.15;     // m: cells this near an occupied cell are passed only at a high price
  double near = 0.45;       // m: cells this near cost more the nearer they are (the middle of gaps)
  double near_cost = 3.0;   // extra cost per metre of a cell at an occupied cell's edge of `near`
  double lethal_cost = 30.0;  // extra cost per metre through a lethal cell (not forbidden: the
                              // robot's own cell may be one, and a plan must still come out)
};

class GridPlanner {
 public:
  GridPlanner() = default;
  explicit GridPlanner(const PlannerConfig& c) : c_(c) {}

  bool started() const { return n_ > 0; }
  // The grid is centred here on the first scan (odometry frame).
  void start(const Vec2& centre);
  // A scan at the odometry pose: each beam's cells free up to its hit (or
  // ray_max), the hit's cell occupied. Beam directions from `beams` (base frame).
  void add_scan(const robot::BasePose& odom, const ScanView& scan, const LaserMount& mount,
                const BeamTable& beams);
  // Marks p (odometry frame) occupied: tests and hand-made maps.
  void mark(const Vec2& p);

  // A* from `from` to `to` over the grid. false when either lies outside it
  // or the goal is walled off; then path() is empty.
  bool plan(const Vec2& from, const Vec2& to);
  const std::vector<Vec2>& path() const { return path_; }  // cell centres, from the start
  double path_length() const { return length_; }           // m, along path()
  // The path's point `ahead` metres along it from its nearest point to p.
  std::optional<Vec2> carrot(const Vec2& p, double ahead) const;
  // Remaining length of the path from its point nearest to p, plus the way there.
  double remaining(const Vec2& p) const;

  bool occupied(const Vec2& p) const;
  int cells_side() const { return n_; }
  // The extra costs (per metre) of entering each cell, as plan() prices them;
  // brought up to date first. Tests compare them with a grid built otherwise.
  const std::vector<float>& costs();

 private:
  int index(const Vec2& p) const;  // -1 outside
  Vec2 centre_of(int i) const;
  void inflate();                  // recomputes the extra costs from the occupied cells
  // Where the clearing's rays may start: every step nearer the laser falls on
  // a cell a pass leaves as it is (add_scan's cost, spared).
  double first_step(const Vec2& at, uint8_t scan_id) const;
  // The extra costs brought up to date (once inflate() has run) only around
  // the cells whose occupancy flipped since: the same costs as a whole
  // inflate(), which took a third of a plan step.
  void update_costs();
  float cost_at(int x, int y) const;  // the largest disc cost of an occupied cell around (x, y)

  struct Offset {  // a cell of the inflation's disc and its cost
    int dx, dy;
    float cost;
  };

  PlannerConfig c_;
  int n_ = 0;
  Vec2 origin_{0, 0};              // the grid's lower corner
  std::vector<int8_t> odds_;       // > 0 occupied, < 0 seen free, 0 unknown
  std::vector<float> extra_;       // per-metre extra cost of entering a cell
  bool dirty_ = true;              // extra_ is stale
  std::vector<Vec2> path_;
  double length_ = 0;
  // A*'s scratch, kept between plans.
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> visit_;
  uint32_t stamp_ = 0;
  std::vector<uint64_t> open_;     // A*'s open list (a heap of (f, cell) keys)
  // The scan that last changed a cell, modulo 256: a quarter of the memory
  // of 32-bit stamps, so that the stamps and odds_ stay in cache.
  std::vector<uint8_t> touched_;
  uint8_t scan_id_ = 0;
  std::vector<Offset> disc_;       // the offsets within `near`, set in start()
  std::vector<int> flipped_;       // cells whose occupancy flipped since the costs' update
};

}  // namespace hibre::avoid
