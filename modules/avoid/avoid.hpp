#pragma once
// AVOID, the paper's obstacle-avoidance module (Section III, after Khatib and
// Chatila 1995), as a pure core: from the latest scan, the odometry pose and
// the time, the repulsive force, the nearest obstacle and the base's
// repulsive velocities q_r^rep; with a goal, a goal-directed mode that drives
// there on its own. No LCM, no clock: time and pose are inputs, and all state
// (mode, hysteresis, progress monitor, point memory, trail) is in AvoidState.
//
// Modes (README.md says why each exists):
//  - idle: no obstacle within the influence distance, no goal: q_rep = 0.
//  - repulse: no goal; q_rep pushes away from what is near, with a
//    tangential term so that a head-on obstacle makes the robot turn, not stop.
//  - goal: the attractive potential pulls toward the goal along the open
//    heading nearest to it (VFH+'s polar choice), bent by the repulsion.
//  - follow_left / follow_right: the progress monitor saw no progress, so the
//    robot follows the obstacle's boundary (wall on that side) until it is
//    closer to the goal than where it met it and the goal's heading is open.
//  - back_up: nothing ahead is safe; the robot reverses, if that is safe.
//  - arrived: within goal_tolerance of the goal.
#include <optional>
#include <string>
#include <vector>

#include "avoid/config.hpp"
#include "avoid/field.hpp"
#include "avoid/planner.hpp"
#include "avoid/points.hpp"
#include "robot/kinematics.hpp"

namespace hibre::avoid {

enum class Mode { idle, repulse, goal, follow_left, follow_right, back_up, arrived };
const char* mode_name(Mode m);

struct Input {
  double time = 0;                 // s, any origin, never going back
  robot::BasePose odom;            // the base in the odometry frame
  ScanView scan;                   // the latest scan
  std::optional<Vec2> goal;        // in the odometry frame: goal mode
};

struct Output {
  bool active = false;        // an obstacle is within the influence distance
  Vec2 force{0, 0};           // the repulsive force (m/s, base frame)
  bool has_nearest = false;
  double nearest_range = 0;   // footprint to the nearest obstacle point (m)
  double nearest_bearing = 0; // its bearing from C (rad, base frame)
  double v = 0, omega = 0;    // the base's velocities (m/s, rad/s)
  robot::WheelCommand q_rep;  // the same as wheel speeds (q_pl = 0)
  Mode mode = Mode::idle;
  double heading = 0;         // the heading the goal mode steers to (rad, base frame)
};

// Everything a step remembers, visible so tests and logs can see it.
struct AvoidState {
  Mode mode = Mode::idle;
  int tangent_sign = 1;          // repulse: which way a head-on obstacle is turned around
  double previous_heading = 0;   // goal: last chosen heading, in the odometry frame
  bool has_previous = false;
  double best_distance = 0;      // progress monitor: closest to the goal so far ...
  double best_time = 0;          // ... and when it got (progress_distance) closer
  bool monitoring = false;
  double hit_distance = 0;       // follow: goal distance when the wall was met,
  Vec2 hit_point{0, 0};          // where (odometry frame),
  bool left_hit = false;         // and whether it has been left since
  double follow_since = 0;
  double retreat_allowed = 0;    // how much farther from the goal than the hit a follow may go
  int traps = 0;                 // how many follows started at a wall (alternates the side)
  double back_up_since = 0;
  double back_up_nearest = 0;    // clearance when the back-up began: it must not shrink
  Mode before_back_up = Mode::goal;
  int spin_sign = 0;             // turning on the spot: the way it turns (0: not spinning) ...
  double spin_turned = 0;        // ... and how far it has turned that way (rad)
  double spin_theta = 0;         // heading at the last spinning step
  PointMemory memory;
  // Where C has been (odometry frame, one point per trail_step, the latest
  // last): the robot's own body swept that corridor, so it is free, and a
  // back-up stays inside it instead of reversing into what the 180-degree
  // laser has never seen.
  std::vector<Vec2> trail;
  std::vector<double> trail_theta;  // the heading at each trail point: the footprint it covered
  // The free-space memory and its plan (config's plan).
  GridPlanner grid;
  double plan_time = -1e18;      // when it last planned
  bool has_plan = false;
};

class Avoid {
 public:
  // Throws std::invalid_argument (validate) for a bad config or robot.
  Avoid(const Config& config, const Robot& robot);

  // One control step. Throws std::invalid_argument for an unusable scan, a
  // pose or goal that is not finite, or a time that went back.
  Output step(const Input& in);

  const AvoidState& state() const { return state_; }
  void reset();  // forgets modes, monitor and memory
  const Config& config() const { return config_; }

 private:
  void goal_mode(const Input& in, const std::vector<Vec2>& pts, const Repulsion& rep, Output& out);
  void repulse_mode(const Repulsion& rep, Output& out);
  // Picks the safe command closest to heading psi (base frame); false if none.
  // margin: the sweep's clearance (config's margin, or a tighter one when nothing else is safe).
  bool drive_toward(double psi, const std::vector<Vec2>& pts, const Repulsion& rep, double margin,
                    const robot::BasePose& odom, Output& out);
  bool back_up(const std::vector<Vec2>& pts, const Repulsion& rep, double margin, const robot::BasePose& odom,
               Output& out);
  // Straight ahead, slowly, when nothing else is safe; false if that is not safe either.
  bool creep(const std::vector<Vec2>& pts, double margin, Output& out);
  // Whether reversing at (v, omega) for t keeps the footprint's rear corners on the trail.
  bool on_trail(const robot::BasePose& odom, double v, double omega, double t) const;
  double follow_heading(int side, const Repulsion& rep) const;

  Config config_;
  Robot robot_;
  Outline outline_;
  double pass_radius_ = 0;  // config's pass_radius, at least the body's half width plus margin
  AvoidState state_;
  double last_time_ = 0;
  bool started_ = false;
  std::vector<Vec2> scan_pts_, all_pts_;
  BeamTable beams_;
  std::vector<double> open_;
  std::vector<uint8_t> shut_;  // headings goal_heading_limit excludes from the choice
  double choice_open(int k) const { return shut_[static_cast<size_t>(k)] ? 0.0 : open_[static_cast<size_t>(k)]; }
};

}  // namespace hibre::avoid
