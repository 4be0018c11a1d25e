#include "barn/trial.hpp"

#include <ctime>
#include <cmath>
#include <random>

#include "avoid/avoid.hpp"
#include "base/limiter.hpp"
#include "base/odometry.hpp"
#include "sick/scan_filter.hpp"
#include "app/simulator.hpp"

namespace hibre::barn {

namespace {
world::World barn_world(const world::BarnGrid& grid, const robot::Geometry& robot, const robot::BasePose& start,
                        bool containment) {
  world::World w;
  w.name = "barn_" + std::to_string(grid.index);
  auto add = [&](const world::Vec2& c) { w.circles.push_back({world::Circle{c, world::kBarnRadius}, 1.0, 90}); };
  for (const auto& c : world::barn_cylinder_centres(grid)) add(c);
  if (containment) {
    for (const auto& c : world::barn_containment_centres()) add(c);
  }
  w.robot.preset = robot.name;
  w.robot.geometry = robot;
  w.robot.start = start;
  return w;
}

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

double uniform(std::mt19937& rng) { return (rng() >> 8) * (1.0 / 16777216.0) * 2 - 1; }  // [-1, 1)
}  // namespace

TrialResult run_trial(const world::BarnGrid& grid, double path_length, const robot::Geometry& robot,
                      const Protocol& protocol, const TrialConfig& config, uint32_t seed, bool measure_avoid,
                      const std::function<void(const TraceRow&)>& trace) {
  // The start jitter: the robot is placed off the nominal start, but believes
  // it is on it (its odometry starts there), as a robot set down by hand.
  std::mt19937 rng(seed * 2654435761u + 17);
  const robot::BasePose start{protocol.start.x() + config.start_jitter * uniform(rng),
                              protocol.start.y() + config.start_jitter * uniform(rng),
                              protocol.start_heading + config.start_jitter * uniform(rng)};
  const robot::BasePose nominal{protocol.start.x(), protocol.start.y(), protocol.start_heading};
  TrialResult r = run_goal(barn_world(grid, robot, start, config.containment), protocol.goal, nominal, path_length,
                           protocol, config, seed, measure_avoid, trace);
  r.world = grid.index;
  return r;
}

TrialResult run_goal(world::World w, const Eigen::Vector2d& world_goal, const robot::BasePose& believed,
                     double path_length,
                     const Protocol& protocol, const TrialConfig& config, uint32_t seed, bool measure_avoid,
                     const std::function<void(const TraceRow&)>& trace) {
  TrialResult result;
  result.seed = seed;
  const robot::Geometry robot = w.robot.geometry;
  sim::SimConfig sc;
  sc.dt = config.sim_dt;
  sc.laser_rate_hz = config.laser_rate_hz;
  sc.camera_rate_hz = 0;
  sc.laser.noise_std = config.laser_noise;
  sc.laser.mount_x = config.laser.x;
  sc.laser.mount_y = config.laser.y;
  sc.laser.mount_yaw = config.laser.yaw;
  sc.seed = seed;
  sim::Simulator simulator(std::move(w), sc);
  const Eigen::Vector2d nominal(believed.x, believed.y);
  const double heading = believed.theta;
  Protocol judge = protocol;
  judge.goal = world_goal;

  sick::ScanFilter filter(sick::FilterConfig{});
  sick::Scan scan;
  std::vector<float> raw;
  base::Odometry odometry(robot);
  base::Limiter limiter(base::limits_of(robot));
  avoid::Avoid avoid(config.avoid, avoid::Robot{robot, config.laser});
  // The goal in the odometry frame: where it is from the nominal start.
  const double c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector2d d = world_goal - nominal;
  const avoid::Vec2 goal(c * d.x() + s * d.y(), -s * d.x() + c * d.y());

  robot::WheelCommand wanted;
  const int base_every = std::max(1, static_cast<int>(std::lround(config.base_period / config.sim_dt)));
  avoid::Mode last_mode = avoid::Mode::idle;
  while (true) {
    const sim::Simulator::Due due = simulator.step();
    const double t = static_cast<double>(simulator.utime()) * 1e-6;
    if (due.laser) {
      const world::LaserScan& l = simulator.laser_scan();
      raw.assign(l.ranges.begin(), l.ranges.end());
      const auto refused = filter.filter(static_cast<float>(l.angle_min), static_cast<float>(l.angle_step),
                                         static_cast<float>(sc.laser.max_range), static_cast<int>(raw.size()), raw,
                                         scan);
      if (!refused) {
        avoid::Input in;
        in.time = t;
        in.odom = odometry.pose();
        in.scan = {scan.ranges.data(), scan.valid.data(), static_cast<int>(scan.ranges.size()), scan.angle_min,
                   scan.angle_increment, scan.range_max};
        in.goal = goal;
        // The thread's CPU time, not the wall clock: on a loaded machine the
        // wall clock also counts the time other processes had the core.
        const double t0 = measure_avoid ? thread_cpu_us() : 0;
        const avoid::Output out = avoid.step(in);
        if (measure_avoid) result.avoid_us.push_back(thread_cpu_us() - t0);
        wanted = out.q_rep;
        const bool following = out.mode == avoid::Mode::follow_left || out.mode == avoid::Mode::follow_right;
        const bool was = last_mode == avoid::Mode::follow_left || last_mode == avoid::Mode::follow_right;
        if (following && !was) ++result.follows;
        if (out.mode == avoid::Mode::back_up) ++result.back_ups;
        last_mode = out.mode;
        if (trace) trace({t, simulator.state().pose(), out.v, out.omega, out.mode, out.heading, out.nearest_range});
      }
    }
    if (simulator.steps() % base_every == 0) {
      const sim::Encoders e = simulator.encoders();
      odometry.update(e.right_wheel_angle, e.left_wheel_angle);
      simulator.set_command(limiter.step(wanted, e.pan_angle, config.base_period));
    }
    TrialState ts;
    ts.time = t;
    ts.position = {simulator.state().x, simulator.state().y};
    ts.collided = simulator.collided();
    if (decided(judge, ts, &result.outcome)) {
      result.time = t;
      result.final_distance = (ts.position - judge.goal).norm();
      if (result.outcome == Outcome::collision) result.collided_with = simulator.truth().collided_with;
      break;
    }
  }
  result.score = score(result.outcome == Outcome::success, result.time, path_length);
  return result;
}

}  // namespace hibre::barn
