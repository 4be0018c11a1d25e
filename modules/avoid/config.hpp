#pragma once
// AVOID's parameters: the repulsive potential field (Khatib 1986, extended by
// Khatib and Chatila 1995), the goal mode's attractive potential, and the
// escapes that keep a potential field out of its known traps (Koren and
// Borenstein 1991): see README.md for why each one is there.
#include <string>

#include "robot/geometry.hpp"

namespace hibre::avoid {

// Where the laser sits on the base (base frame B of robot/geometry.hpp).
struct LaserMount {
  double x = 0, y = 0, yaw = 0;
};

struct Config {
  // Repulsive field. An obstacle point at distance d from the footprint pushes
  // with eta (1/d - 1/d0) / d^2 (the FIRAS function's gradient) while d < d0.
  double influence_distance = 0.8;  // d0 (m), from the footprint's outline
  double gain = 0.004;              // eta (m^3/s): the force is in m/s
  double force_max = 1.5;           // |F_rep| cap (m/s)
  int sectors = 36;                 // the nearest point per sector around C counts once
  double turn_gain = 2.0;           // omega per unit of lateral force or heading error (1/s)

  // Speeds of the commands AVOID makes (the base limits them again).
  double v_max = 1.3;      // m/s (BARN's 250 tuning worlds: 1.0 left the wall-follower too slow to
                           // find the way out of the start room in 100 s; 1.5 and 2.0 collide)
  double omega_max = 2.0;  // rad/s
  double v_back = 0.25;    // backing-up speed (m/s)
  double accel = 1.5;      // m/s^2: speed allowed by the free distance, v = sqrt(2 a d)

  // Safety: a command is checked by sweeping the footprint, grown by margin,
  // along its arc for `horizon` seconds against the obstacle points.
  double margin = 0.04;    // m
  double tight_margin = 0.025; // m: the margin of a last try when nothing is safe with `margin`
                               // (wedged between posts, a robot that only accepts `margin`
                               // freezes for good; contact is still excluded)
  double horizon = 0.6;    // s
  double slow_distance = 0.35;  // footprint clearance (m) below which the speed scales down

  // Goal mode.
  double goal_tolerance = 0.2;   // m: arrived
  double lookahead = 1.5;        // m: a direction is open if a disc passes this far (or to the goal)
  double pass_radius = 0.25;     // m: the disc (half the width, plus a margin)
  int directions = 72;           // candidate headings over a full turn
  double cost_goal = 5.0;        // VFH+ costs: off the goal's bearing,
  double cost_heading = 1.5;     // off the current heading,
  double cost_previous = 2.0;    // off the previous choice (hysteresis); the goal's
                                 // weight exceeds the two others', so that in the open
                                 // the goal wins (VFH+'s rule)
  double cost_open = 4.0;        // and short of the lookahead (per fraction of it missing)
  double seen_half_angle = M_PI / 2;  // rad: beyond this off the laser's axis, a heading is
                                 // taken as open no farther than the memory reaches
  double min_open = 0.5;         // m: when no heading is open to the lookahead, the
                                 // cheapest open this far (the cost above has hysteresis)
  double repulsion_weight = 0.5; // how much the repulsive force bends the chosen heading
  double goal_heading_limit = M_PI;  // rad: no heading farther than this off the goal's bearing
                                 // counts as open. A robot that servoes on a target with a pan
                                 // camera must keep the target within the pan's reach while it
                                 // goes round an obstacle (pan_max less some of the field of
                                 // view); pi: no limit (BARN's escapes need every heading)

  // Escapes.
  double progress_distance = 0.3;  // m: the goal must get this much closer ...
  double progress_window = 4.0;    // s: ... within this time, or the robot follows a wall
  double follow_distance = 0.5;    // m: open distance the wall-follower keeps ahead
  double follow_max = 30.0;        // s: then it swaps sides
  double leave_margin = 0.3;       // m: leaves the wall this much closer than it met it ...
  double leave_open = 1.0;         // m: ... with the goal's heading open this far
  double follow_retreat = 2.0;     // m: a follow that gets this much farther from the goal than
                                   // where it met the wall swaps sides (it circles a room)
  double loop_radius = 0.4;        // m: back this near where it met the wall: a full loop
  double back_up_time = 1.5;       // s: longest back-up
  bool back_up_on_trail = true;    // a back-up keeps the rear corners on the way the robot came
  double back_up_loss = 0.02;      // m: a back-up stops when the clearance shrinks this much
                                   // (it is backing into what the 180-degree laser never saw)

  // Short memory of obstacle points out of the laser's view (m around C).
  double memory_radius = 1.2;
  int memory_max = 600;

  // The free-space memory and its planner (planner.hpp): off by default, so
  // that the missions that blend avoid into the servo keep their behaviour.
  // On, the goal mode pulls toward a point plan_carrot down an A* path over
  // an occupancy grid of past scans, and the progress monitor measures the
  // path's length instead of the straight distance.
  bool plan = false;
  double plan_period = 0.25;  // s between plans (the grid changes slowly)
  double plan_carrot = 1.0;   // m down the path: the heading the goal mode pulls along
  double plan_size = 24.0;    // m: the grid's side, centred on the first pose
  // m: the plan passes no nearer to an occupied cell than the robot's half
  // width plus this, but at a high price (a gap the body does not fit is
  // the last way tried, not a way: the reactive layer would refuse it)
  double plan_clearance = 0.0;
};

// Throws std::invalid_argument naming the first bad field.
void validate(const Config& c);

// The robot: footprint (for distances), wheels (for q_r^rep), and the laser's pose.
struct Robot {
  robot::Geometry geometry;
  LaserMount laser;
};
void validate(const Robot& r);

}  // namespace hibre::avoid
