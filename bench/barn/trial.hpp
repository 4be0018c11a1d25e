#pragma once
// One BARN trial in process: the simulator core (sim/app/simulator.hpp: exact
// arcs, collisions, the laser; no camera) plays the Jackal in a BARN world;
// the robot's software is the real cores, wired as the modules are: the sick
// driver's filter makes the scan, the base's odometry the pose, AVOID in goal
// mode the command, and the base's limiter applies speed and acceleration
// limits every base period. Only the protocol's judge reads the ground truth.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "avoid/avoid.hpp"
#include "avoid/config.hpp"
#include "barn/protocol.hpp"
#include "robot/geometry.hpp"
#include "world/barn.hpp"
#include "world/world.hpp"

namespace hibre::barn {

struct TrialConfig {
  // BARN's goal mode runs with the free-space memory and its planner (as the
  // barn missions do): on the 250 tuning worlds it took success from 0.88 to 0.98.
  avoid::Config avoid = [] {
    avoid::Config c;
    c.plan = true;
    return c;
  }();
  avoid::LaserMount laser{0.12, 0, 0};  // the Jackal's front laser
  double laser_noise = 0.01;            // m
  double start_jitter = 0.1;            // m on x and y, and 0.1 rad per m on the heading
  double sim_dt = 0.005;                // s
  double laser_rate_hz = 40;            // the SICK's 25 ms cycle
  double base_period = 0.01;            // s, the base module's
  bool containment = true;
};

struct TrialResult {
  int world = 0;
  uint32_t seed = 0;
  Outcome outcome = Outcome::timeout;
  double time = 0;     // s of simulated time at the outcome
  double score = 0;
  std::string collided_with;
  double final_distance = 0;        // centre to the goal (m)
  std::vector<double> avoid_us;     // time of each avoid step (us), if measured
  int follows = 0;                  // wall-follow escapes started
  int back_ups = 0;                 // steps spent backing up
};

// What the avoid core did at one scan, with where the robot truly was.
struct TraceRow {
  double time = 0;
  robot::BasePose truth;
  double v = 0, omega = 0;  // avoid's command (before the base's limits)
  avoid::Mode mode = avoid::Mode::idle;
  double heading = 0;        // the heading chosen (base frame)
  double nearest = 0;        // footprint to the nearest point (m)
};

// Drives `world` from its start to `goal` (world frame) with the protocol's
// rules (success radius, timeout); the same loop as run_trial. The robot's
// odometry starts at `believed_start` (the goal it is given is relative to it).
TrialResult run_goal(world::World world, const Eigen::Vector2d& goal, const robot::BasePose& believed_start,
                     double path_length,
                     const Protocol& protocol, const TrialConfig& config, uint32_t seed,
                     bool measure_avoid = false, const std::function<void(const TraceRow&)>& trace = {});

// Runs world `grid` with seed (laser noise and start jitter). path_length is
// the world's L for the score. measure_avoid: time each avoid step.
TrialResult run_trial(const world::BarnGrid& grid, double path_length, const robot::Geometry& robot,
                      const Protocol& protocol, const TrialConfig& config, uint32_t seed,
                      bool measure_avoid = false, const std::function<void(const TraceRow&)>& trace = {});

}  // namespace hibre::barn
