#include "avoid/avoid_module.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <hibre/avoid_goal_t.hpp>
#include <hibre/avoid_result_t.hpp>
#include <hibre/avoid_state_t.hpp>
#include <hibre/empty_t.hpp>
#include <hibre/nav_goal_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/scan_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "avoid/avoid.hpp"
#include "robot/geometry_yaml.hpp"
#include "runtime/context.hpp"
#include "runtime/one_step.hpp"
#include "shared/robot_parameter.hpp"

namespace hibre::avoid {

namespace {

// A GotoGoal's goal, set by its start() and cleared by its end: the periodic
// step (which owns the core) runs goal mode while it is set.
struct Goal {
  Vec2 point{0, 0};
  bool arrived = false;
};

struct State {
  std::optional<Avoid> core;        // rebuilt when a parameter changes
  std::string config_error;         // the last configuration the core refused
  std::optional<Goal> goal;
  hibre::avoid_state_t poster{};
  Output last;                      // the latest step's output
  int64_t steps = 0, bad_scans = 0;
  int follows = 0;                  // wall-following escapes started (counted on entry)
  std::string last_error;           // the last step the core refused, and why
};
State& avoid_state(rt::Context& ctx) { return ctx.state<State>(); }

// The core's parameters that a mission may tune, each a Config member.
struct Tunable {
  const char* name;
  double Config::*field;
  const char* doc;
};
const Tunable kTunables[] = {
    {"influence_distance", &Config::influence_distance, "d0: obstacles nearer than this (m, from the footprint) repel"},
    {"gain", &Config::gain, "eta of the FIRAS field (m^3/s)"},
    {"force_max", &Config::force_max, "cap of the repulsive force (m/s)"},
    {"turn_gain", &Config::turn_gain, "omega per unit of lateral force or heading error (1/s)"},
    {"v_max", &Config::v_max, "fastest command (m/s)"},
    {"omega_max", &Config::omega_max, "fastest turn (rad/s)"},
    {"margin", &Config::margin, "footprint growth for the swept-command check (m)"},
    {"slow_distance", &Config::slow_distance, "clearance below which commands slow down (m)"},
    {"goal_tolerance", &Config::goal_tolerance, "goal mode: arrived within this (m)"},
    {"lookahead", &Config::lookahead, "goal mode: a heading is open if a disc passes this far (m)"},
    {"progress_window", &Config::progress_window, "goal mode: no progress for this long starts a wall-follow (s)"},
    {"follow_max", &Config::follow_max, "a wall-follow swaps sides after this (s)"},
    {"goal_heading_limit", &Config::goal_heading_limit,
     "goal mode: no heading farther off the goal's bearing is open (rad; pi: none)"},
    {"plan_carrot", &Config::plan_carrot, "planner: the goal mode pulls toward the path's point this far along (m)"},
    {"plan_period", &Config::plan_period, "planner: time between plans (s)"},
};
constexpr size_t kNTunables = sizeof(kTunables) / sizeof(kTunables[0]);

struct Ports {
  rt::Param<std::string> robot;
  std::vector<rt::Param<double>> tunables;  // in kTunables' order
  rt::Param<double> laser_x, laser_y, laser_yaw;
  rt::Poster<hibre::avoid_state_t> avoid;
  rt::Poster<hibre::wheel_command_t> command;
  rt::Input<hibre::scan_t> scan;
  rt::Input<hibre::odometry_t> odometry;
  rt::Input<hibre::nav_goal_t> goal;
  rt::Param<double> max_goal_age_s;
  rt::Param<bool> plan;
  rt::Param<double> plan_clearance;  // may be negative: not among the positive tunables
};
using IO = std::shared_ptr<const Ports>;

void configure(rt::Context& ctx, const Ports& io) {
  State& st = avoid_state(ctx);
  Config c;
  for (size_t i = 0; i < kNTunables; ++i) c.*(kTunables[i].field) = io.tunables[i].get();
  c.plan = io.plan.get();
  c.plan_clearance = io.plan_clearance.get();
  try {
    Robot r{robot::load_robot(io.robot.get()), LaserMount{io.laser_x.get(), io.laser_y.get(), io.laser_yaw.get()}};
    st.core.emplace(c, r);
    st.config_error.clear();
  } catch (const std::exception& e) {
    // Each parameter was validated alone; together they may clash (the core
    // says which). Keep the last good core.
    st.config_error = e.what();
  }
}

void send_command(const Ports& io, double q_ri, double q_le) {
  hibre::wheel_command_t c{};
  c.q_ri = q_ri;
  c.q_le = q_le;
  io.command.publish(c);
}

void fill_poster(State& st, const Output& out, int64_t scan_utime, const robot::BasePose& pose) {
  hibre::avoid_state_t& p = st.poster;
  p.scan_utime = scan_utime;
  p.active = out.active;
  p.mode = mode_name(out.mode);
  p.force[0] = out.force.x();
  p.force[1] = out.force.y();
  p.has_nearest = out.has_nearest;
  p.nearest_range = out.nearest_range;
  p.nearest_bearing = out.nearest_bearing;
  p.v = out.v;
  p.omega = out.omega;
  p.q_rep[0] = out.q_rep.q_ri;
  p.q_rep[1] = out.q_rep.q_le;
  p.heading = out.heading;
  p.has_goal = st.goal.has_value();
  p.goal[0] = st.goal ? st.goal->point.x() : 0.0;
  p.goal[1] = st.goal ? st.goal->point.y() : 0.0;
  p.goal_distance = st.goal ? (st.goal->point - Vec2(pose.x, pose.y)).norm() : 0.0;
  p.steps = st.steps;
}

// One core step per new scan (with a pose); the poster follows every step.
void every_period(rt::Context& ctx, const Ports& io) {
  State& st = avoid_state(ctx);
  const hibre::scan_t* scan = io.scan.take_new();
  const hibre::odometry_t* odom = io.odometry.latest();
  if (scan == nullptr || odom == nullptr || !st.core) return;
  Input in;
  in.time = ctx.now_s();
  in.odom = {odom->x, odom->y, odom->theta};
  in.scan = {scan->ranges.data(), scan->valid.data(), scan->n, scan->angle_min,
             scan->angle_increment, scan->range_max};
  if (st.goal && !st.goal->arrived) {
    in.goal = st.goal->point;
  } else if (const hibre::nav_goal_t* g = io.goal.latest();
             !st.goal && g != nullptr && g->valid &&
             static_cast<double>(ctx.now_utime() - g->header.utime) * 1e-6 <= io.max_goal_age_s.get()) {
    // The servo's goal view, estimated by pancomp: goal mode steers around
    // what stands on the servo's way instead of only pushing back from it
    // (pancomp/target_goal.hpp says why). Commands still come from the servo.
    in.goal = Vec2(g->x, g->y);
  }
  const Mode before = st.core->state().mode;
  try {
    st.last = st.core->step(in);
  } catch (const std::invalid_argument& e) {
    // A scan the core cannot use (its size against its angles): no command
    // from it, and the module goes on with the next one.
    ++st.bad_scans;
    st.last_error = e.what();
    st.last = Output{};
  }
  ++st.steps;
  const bool follow = st.last.mode == Mode::follow_left || st.last.mode == Mode::follow_right;
  if (follow && before != st.last.mode) ++st.follows;
  if (st.goal && st.last.mode == Mode::arrived) st.goal->arrived = true;
  fill_poster(st, st.last, scan->header.utime, in.odom);
  io.avoid.publish(st.poster);
  if (st.goal) send_command(io, st.last.q_rep.q_ri, st.last.q_rep.q_le);
}

class GotoGoal : public rt::Activity<hibre::avoid_goal_t, hibre::avoid_result_t> {
 public:
  explicit GotoGoal(IO io) : io_(std::move(io)) {}
  rt::Outcome start(rt::Context& ctx) override {
    if (!std::isfinite(input.x) || !std::isfinite(input.y))
      return rt::Outcome::Error(rt::exc::kInvalidArgument, "the goal (x, y) must be finite");
    if (!std::isfinite(input.timeout_s) || !(input.timeout_s > 0))
      return rt::Outcome::Error(rt::exc::kInvalidArgument,
                                "timeout_s must be finite and > 0, got " + std::to_string(input.timeout_s));
    State& st = avoid_state(ctx);
    if (!st.core) return rt::Outcome::Error(rt::exc::kInvalidArgument, "no usable configuration: " + st.config_error);
    // A new goal starts the escapes afresh (progress monitor, modes, memory).
    st.core->reset();
    st.goal = Goal{Vec2(input.x, input.y), false};
    st.follows = 0;
    start_utime_ = ctx.now_utime();
    start_steps_ = st.steps;
    return rt::Outcome::Ok();
  }
  rt::Step step(rt::Context& ctx) override {
    State& st = avoid_state(ctx);
    const double elapsed = static_cast<double>(ctx.now_utime() - start_utime_) * 1e-6;
    output.elapsed_s = elapsed;
    output.steps = st.steps - start_steps_;
    output.follows = st.follows;
    output.distance = st.poster.has_goal ? st.poster.goal_distance : -1;
    if (st.goal && st.goal->arrived) return end(ctx, rt::Step::Done());
    if (elapsed >= input.timeout_s)
      return end(ctx, rt::Step::Fail(kTimeout, "not at the goal after " + std::to_string(input.timeout_s) + " s"));
    if (elapsed >= 1.0 && io_->odometry.latest() == nullptr)
      return end(ctx, rt::Step::Fail(kNoOdometry, "no odometry within 1 s: the pose is unknown"));
    return rt::Step::Continue();
  }
  void stop(rt::Context& ctx) override { end(ctx, rt::Step::Done()); }
  std::string state() const override { return "driving"; }

 private:
  rt::Step end(rt::Context& ctx, rt::Step how) {
    State& st = avoid_state(ctx);
    st.goal.reset();
    if (st.core) st.core->reset();
    send_command(*io_, 0, 0);
    return how;
  }
  IO io_;
  int64_t start_utime_ = 0, start_steps_ = 0;
};

}  // namespace

rt::ModuleSpec make_spec() {
  namespace v = rt::validators;
  rt::ModuleSpec spec("avoid",
                      "AVOID: the repulsive potential field from the latest scan (Khatib; Khatib and Chatila), "
                      "with a goal mode and the escapes of a reactive field (README.md)");
  spec.state(std::make_shared<State>()).period(0.025);
  const Config defaults;
  auto robot = robot::declare_robot_parameter(spec, "robot geometry: its footprint and wheels (eq. 13)");
  std::vector<rt::Param<double>> tunables;
  for (const Tunable& t : kTunables)
    tunables.push_back(spec.param<double>(t.name, defaults.*(t.field), t.doc, v::positive()));
  Ports ports{
      robot,
      std::move(tunables),
      spec.param<double>("laser_x", 0.0, "the laser's position on the base, x (m)", v::in_range(-10, 10)),
      spec.param<double>("laser_y", 0.0, "the laser's position on the base, y (m)", v::in_range(-10, 10)),
      spec.param<double>("laser_yaw", 0.0, "the laser's yaw on the base (rad)", v::in_range(-M_PI, M_PI)),
      spec.poster<hibre::avoid_state_t>("avoid", "AVOID's output for the latest scan"),
      spec.poster<hibre::wheel_command_t>("command", "goal mode's wheel speeds while GotoGoal runs"),
      spec.input<hibre::scan_t>("scan", kDefaultScanChannel, "the laser driver's scans"),
      spec.input<hibre::odometry_t>("odometry", kDefaultOdometryChannel, "the base's odometry"),
      spec.input<hibre::nav_goal_t>("goal", kDefaultGoalChannel,
                                    "a goal for goal mode without a GotoGoal (pancomp's goal view estimate)"),
      spec.param<double>("max_goal_age_s", 0.3, "an older goal poster is not used (repulse mode)", v::positive()),
      spec.param<bool>("plan", defaults.plan,
                       "goal mode: a memory of free space (an occupancy grid of past scans) and A* over it "
                       "choose the way (planner.hpp)"),
      spec.param<double>("plan_clearance", defaults.plan_clearance,
                         "planner: cells nearer an obstacle than the half width plus this are priced as lethal (m)",
                         v::in_range(-0.2, 1.0)),
  };
  const IO io = std::make_shared<const Ports>(std::move(ports));
  // A scan is answered when it comes (a step per scan): odometry and goals
  // are read as they stand then.
  spec.trigger(io->scan);
  spec.on_parameters([io](rt::Context& ctx) { configure(ctx, *io); });
  spec.exception(kNoOdometry, "no odometry: the robot's pose is unknown")
      .exception(kTimeout, "the goal was not reached within timeout_s");
  spec.activity<GotoGoal>("GotoGoal", "goal mode to (x, y) in the odometry frame; DONE on arrival",
                          [io] { return std::make_unique<GotoGoal>(io); })
      .raises({kNoOdometry, kTimeout});
  spec.activity<rt::OneStep>("Stop", "a zero command; interrupts GotoGoal", [io] {
        return std::make_unique<rt::OneStep>("stopping", [io](rt::Context&) { send_command(*io, 0, 0); });
      })
      .interrupts({"GotoGoal"});
  spec.every_period([io](rt::Context& ctx) { every_period(ctx, *io); });
  return spec;
}

}  // namespace hibre::avoid
