#include "base/base_module.hpp"

#include <cmath>
#include <memory>

#include <hibre/base_limits_t.hpp>
#include <hibre/base_safety_t.hpp>
#include <hibre/base_velocity_t.hpp>
#include <hibre/empty_t.hpp>
#include <hibre/hw_encoders_t.hpp>
#include <hibre/hw_motors_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/scan_t.hpp>
#include <hibre/text_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "base/driver.hpp"
#include "runtime/context.hpp"
#include "robot/geometry_yaml.hpp"
#include "shared/robot_parameter.hpp"

namespace hibre::base {

namespace {

using robot::kDefaultRobot;
using robot::load_robot;

// The module's state. The driver is configured from the parameters by
// configure(), when they change, so that SetParameter takes effect at once.
struct State {
  Driver driver{load_robot(kDefaultRobot), 0.1};
  std::string robot = kDefaultRobot;  // the robot the driver was configured with
  int64_t bad_commands = 0, bad_encoders = 0;  // not finite: ignored
  std::string config_error;  // the robot parameter that could not be loaded (the last one)
};
State& base(rt::Context& ctx) { return ctx.state<State>(); }

// The handles of what make_spec() declares.
struct Ports {
  rt::Param<std::string> robot;
  rt::Param<double> watchdog_s, max_wheel_speed, max_wheel_accel, max_pan_rate;
  rt::Output<hibre::hw_motors_t> motors;
  rt::Poster<hibre::odometry_t> odometry;
  rt::Input<hibre::wheel_command_t> command, goal_command;
  rt::Input<hibre::hw_encoders_t> encoders;
  // The safety layer (safety.hpp).
  rt::Param<bool> safety;
  rt::Param<double> stop_margin, slowdown_distance, slowdown_speed, reaction_s, scan_timeout_s;
  rt::Param<double> laser_x, laser_y, laser_yaw;
  rt::Input<hibre::scan_t> scan;
  rt::Poster<hibre::base_safety_t> safety_poster;
};

// A limit parameter: 0 means the robot's physical limit; a larger value than
// that (after the robot changed) is capped to it.
double effective(double param, double physical) { return param > 0 ? std::min(param, physical) : physical; }

void configure(rt::Context& ctx, const Ports& io) {
  State& st = base(ctx);
  const std::string robot = io.robot.get();
  if (robot != st.robot) {
    st.robot = robot;
    try {
      st.driver.set_geometry(load_robot(robot));  // the validator loaded it already...
      st.config_error.clear();
    } catch (const std::exception& e) {
      st.config_error = e.what();  // ...but the file may have changed since: keep the last robot
    }
  }
  st.driver.set_watchdog(io.watchdog_s.get());
  const Limits phys = st.driver.physical_limits();
  Limits l = phys;
  l.wheel_speed_max = effective(io.max_wheel_speed.get(), phys.wheel_speed_max);
  l.wheel_accel_max = effective(io.max_wheel_accel.get(), phys.wheel_accel_max);
  l.pan_rate_max = effective(io.max_pan_rate.get(), phys.pan_rate_max);
  st.driver.set_limits(l);
  SafetyConfig c;
  c.enabled = io.safety.get();
  c.stop_margin = io.stop_margin.get();
  c.slowdown_distance = io.slowdown_distance.get();
  c.slowdown_speed = io.slowdown_speed.get();
  c.reaction_s = io.reaction_s.get();
  c.scan_timeout_s = io.scan_timeout_s.get();
  c.laser = {io.laser_x.get(), io.laser_y.get(), io.laser_yaw.get()};
  st.driver.set_safety(c);  // each value was validated on its own: this cannot throw
}

void fill(rt::Context& ctx, hibre::odometry_t& o) {
  const Driver& d = base(ctx).driver;
  o.header.source = ctx.module();
  o.header.utime = ctx.now_utime();
  o.x = d.pose().x;
  o.y = d.pose().y;
  o.theta = d.pose().theta;
  if (const auto& e = d.encoders()) {
    const robot::BaseTwist t =
        robot::to_twist(d.geometry(), {e->right_wheel_speed, e->left_wheel_speed, e->pan_rate});
    o.v = t.v;
    o.w = t.omega;
    o.pan = e->pan_angle;
    o.pan_rate = e->pan_rate;
    o.q_ri = e->right_wheel_speed;
    o.q_le = e->left_wheel_speed;
  }
  o.cmd_q_ri = d.last_command().q_ri;
  o.cmd_q_le = d.last_command().q_le;
  o.cmd_q_pan = d.last_command().q_pl;
  o.enabled = d.enabled();
}

// Takes the inputs that came since the last period.
void read_inputs(rt::Context& ctx, const Ports& io) {
  State& st = base(ctx);
  if (const auto* e = io.encoders.take_new()) {
    if (!st.driver.on_encoders({e->right_wheel_angle, e->left_wheel_angle, e->pan_angle,
                                e->right_wheel_speed, e->left_wheel_speed, e->pan_rate}))
      ++st.bad_encoders;
  }
  // Two command inputs, the newest wins (the goal's when both came this
  // period): a go-to-goal (avoid's goal mode) and then the servo take turns
  // without remapping the base between two tasks.
  for (const auto* in : {&io.command, &io.goal_command}) {
    if (const auto* c = in->take_new()) {
      // The watchdog counts from this period: when the task first sees the command.
      if (!st.driver.on_command({c->q_ri, c->q_le, c->q_pan}, ctx.now_utime())) ++st.bad_commands;
    }
  }
  if (const auto* s = io.scan.take_new()) {
    const int n = std::max<int>(0, s->n);
    const std::vector<float> ranges(s->ranges.begin(), s->ranges.begin() + std::min<size_t>(n, s->ranges.size()));
    const std::vector<bool> valid(s->valid.begin(), s->valid.begin() + std::min<size_t>(n, s->valid.size()));
    st.driver.on_scan(scan_points(ranges, valid, s->angle_min, s->angle_increment, st.driver.safety().laser),
                      ctx.now_utime());
  }
}

void publish_safety(rt::Context& ctx, const Ports& io, const SafetyVerdict& v) {
  const Driver& d = base(ctx).driver;
  hibre::base_safety_t m{};
  m.enabled = d.safety().enabled;
  m.state = to_string(v.state);
  m.scale = v.scale;
  m.free_distance = std::isinf(v.free_distance) ? -1 : v.free_distance;
  m.points = static_cast<int32_t>(d.scan_points().size());
  m.scan_age_s = d.scan_utime() < 0 ? -1 : static_cast<double>(ctx.now_utime() - d.scan_utime()) * 1e-6;
  io.safety_poster.publish(m);
}

void every_period(rt::Context& ctx, const Ports& io) {
  State& st = base(ctx);
  read_inputs(ctx, io);
  // The acceleration limit counts on the time since the last step (shorter
  // than a period when a command triggered it); the pan's angle limits on
  // the period, the longest a command stays in force.
  const PeriodOutput out = st.driver.period(ctx.now_utime(), ctx.period_s(), ctx.step_s());
  hibre::hw_motors_t m{};
  m.utime = ctx.now_utime();
  m.q_ri = out.motors.q_ri;
  m.q_le = out.motors.q_le;
  m.q_pan = out.motors.q_pl;
  io.motors.send(m);
  hibre::odometry_t o{};
  fill(ctx, o);
  o.watchdog_tripped = out.watchdog_tripped;
  o.command_source = to_string(out.source);
  io.odometry.publish(o);
  publish_safety(ctx, io, out.safety);
}

class SetVelocity : public rt::Activity<hibre::base_velocity_t, hibre::odometry_t> {
 public:
  rt::Outcome start(rt::Context& ctx) override {
    Driver& d = base(ctx).driver;
    const DriveRequest r{input.v, input.w, input.pan_rate, input.duration_s};
    if (auto refused = d.check_drive(r)) {
      const char* exception = refused->kind == Refusal::Kind::Disabled ? kDisabled
                              : refused->kind == Refusal::Kind::Limit  ? kLimit
                                                                       : rt::exc::kInvalidArgument;
      return rt::Outcome::Error(exception, refused->message);
    }
    token_ = d.start_drive(r);
    return rt::Outcome::Ok();
  }
  rt::Step step(rt::Context& ctx) override {
    Driver& d = base(ctx).driver;
    const DriveStatus s = d.drive_status(token_);
    phase_ = s.phase;
    if (s.phase == DrivePhase::Driving || s.phase == DrivePhase::Stopping) return rt::Step::Continue();
    d.end_drive(token_);
    if (s.phase == DrivePhase::Finished) {
      fill(ctx, output);
      output.command_source = to_string(CommandSource::Drive);
      return rt::Step::Done();
    }
    if (s.reason == "disabled") return rt::Step::Fail(kDisabled, "SetVelocity ended by Disable");
    if (s.reason == "stopped") return rt::Step::Fail(kStopped, "SetVelocity ended by Stop");
    return rt::Step::Fail(rt::exc::kInternal, "SetVelocity lost its drive (" + s.reason + ")");
  }
  // Interrupted (by another SetVelocity), aborted or shut down: a ramped stop.
  void stop(rt::Context& ctx) override { base(ctx).driver.end_drive(token_); }
  std::string state() const override { return phase_ == DrivePhase::Stopping ? "stopping" : "driving"; }

 private:
  uint64_t token_ = 0;
  DrivePhase phase_ = DrivePhase::Driving;
};

using Empty = hibre::empty_t;

// A limit parameter's validator: 0 (the robot's) or in (0, the robot's physical limit].
rt::Validator limit_validator(std::shared_ptr<State> st, double Limits::*field) {
  return [st, field](const nlohmann::json& v) -> std::optional<std::string> {
    const double x = v.get<double>();
    const double phys = st->driver.physical_limits().*field;
    if (!std::isfinite(x) || x < 0) return "must be finite and >= 0 (0: the robot's limit)";
    if (x > phys) return "is above the robot's physical limit " + std::to_string(phys);
    return std::nullopt;
  };
}

}  // namespace

rt::ModuleSpec make_spec() {
  auto st = std::make_shared<State>();
  rt::ModuleSpec spec("base",
                      "the wheel and pan driver: limits (speed, acceleration keeping the curvature, "
                      "pan rate and angle), a watchdog on the command's reception time, odometry "
                      "from the encoders (eq. 13, exact arcs); every period it sends hibre.hw_motors_t "
                      "on its output `motors` (HIBRE_HW/motors)");
  spec.state(st).period(0.01);
  auto io = std::make_shared<const Ports>(Ports{
      robot::declare_robot_parameter(
          spec, "robot geometry and physical limits: a preset name (libs/robot/presets) or a YAML path"),
      spec.param<double>("watchdog_s", 0.1,
                         "stop (ramped) when the latest command was received longer ago than this (s)",
                         rt::validators::in_range(0.01, 60)),
      spec.param<double>("max_wheel_speed", 0.0, "wheel speed limit (rad/s); 0: the robot's",
                         limit_validator(st, &Limits::wheel_speed_max)),
      spec.param<double>("max_wheel_accel", 0.0, "wheel acceleration limit (rad/s^2); 0: the robot's",
                         limit_validator(st, &Limits::wheel_accel_max)),
      spec.param<double>("max_pan_rate", 0.0, "pan rate limit (rad/s); 0: the robot's",
                         limit_validator(st, &Limits::pan_rate_max)),
      spec.output<hibre::hw_motors_t>("motors", kDefaultMotorsChannel,
                                      "the limited joint velocities, to the hardware, every period"),
      spec.poster<hibre::odometry_t>("odometry",
                                     "pose from the encoders, measured and commanded speeds, state; "
                                     "every period"),
      spec.input<hibre::wheel_command_t>("command", kDefaultCommandChannel,
                                         "wheel and pan velocity command (servo, avoid or a user)"),
      spec.input<hibre::wheel_command_t>("goal_command", kDefaultGoalCommandChannel,
                                         "wheel command of a go-to-goal (avoid's goal mode); the newest "
                                         "of command and goal_command drives"),
      spec.input<hibre::hw_encoders_t>("encoders", kDefaultEncodersChannel,
                                       "wheel angles and speeds, pan angle and rate (hardware)"),
      spec.param<bool>("safety", true,
                       "the safety layer: cap any command so that the footprint stops before a laser point"),
      spec.param<double>("safety_stop_margin", 0.05, "gap kept between the footprint and a point (m)",
                         rt::validators::in_range(0.005, 1)),
      spec.param<double>("safety_slowdown_distance", 0.5,
                         "free arc length under which the speed is capped to safety_slowdown_speed (m)",
                         rt::validators::in_range(0, 10)),
      spec.param<double>("safety_slowdown_speed", 0.3, "speed cap in the slowdown zone (m/s)",
                         rt::validators::in_range(0.01, 10)),
      spec.param<double>("safety_reaction_s", 0.1,
                         "time travelled at the current speed before braking starts: the scan's age, a period (s)",
                         rt::validators::in_range(0, 2)),
      spec.param<double>("safety_scan_timeout_s", 0.5, "an older scan is not used: the layer is inactive (s)",
                         rt::validators::in_range(0.01, 10)),
      spec.param<double>("laser_x", 0.0, "the laser's position in the base frame, forward (m)",
                         rt::validators::in_range(-5, 5)),
      spec.param<double>("laser_y", 0.0, "the laser's position in the base frame, left (m)",
                         rt::validators::in_range(-5, 5)),
      spec.param<double>("laser_yaw", 0.0, "the laser's yaw in the base frame (rad)",
                         rt::validators::in_range(-M_PI, M_PI)),
      spec.input<hibre::scan_t>("scan", kDefaultScanChannel, "validated laser scans, for the safety layer"),
      spec.poster<hibre::base_safety_t>("safety",
                                        "the safety layer's state, scale and free distance; every period"),
  });
  // A command reaches the motors when it comes; the period (10 ms) still
  // runs the watchdog, the ramps and the odometry when no command comes.
  spec.trigger(io->command).trigger(io->goal_command);
  spec.exception(kDisabled, "the base is disabled (SetVelocity refused, or ended by Disable)")
      .exception(kLimit, "the requested velocity is beyond the current limits")
      .exception(kStopped, "SetVelocity ended early by Stop");
  spec.on_parameters([io](rt::Context& ctx) { configure(ctx, *io); });
  spec.function<Empty, Empty>("Enable", "drive the motors again (after Disable)",
                              [](rt::Context& ctx, const Empty&, Empty&) {
                                base(ctx).driver.enable();
                                return rt::Outcome::Ok();
                              });
  spec.function<Empty, Empty>("Disable",
                              "zero command at once and always until Enable; ends SetVelocity",
                              [](rt::Context& ctx, const Empty&, Empty&) {
                                base(ctx).driver.disable();
                                return rt::Outcome::Ok();
                              });
  spec.function<Empty, Empty>("Stop",
                              "ramped stop; ends SetVelocity; the base waits for a newer command",
                              [](rt::Context& ctx, const Empty&, Empty&) {
                                base(ctx).driver.stop();
                                return rt::Outcome::Ok();
                              });
  spec.function<hibre::base_limits_t, Empty>(
      "SetLimits", "wheel speed, wheel acceleration and pan rate limits (0 keeps one as it is)",
      [io](rt::Context& ctx, const hibre::base_limits_t& in, Empty&) {
        const Driver& d = base(ctx).driver;
        Limits wanted = d.limits();
        const std::pair<double, double*> fields[] = {{in.max_wheel_speed, &wanted.wheel_speed_max},
                                                     {in.max_wheel_accel, &wanted.wheel_accel_max},
                                                     {in.max_pan_rate, &wanted.pan_rate_max}};
        for (const auto& [value, target] : fields)
          if (value != 0) *target = value;  // a NaN is not 0: check_within refuses it
        if (auto why = check_within(wanted, d.physical_limits()))
          return rt::Outcome::Error(rt::exc::kInvalidArgument, *why);
        // Through the parameters, so that GetParameters shows the limits in force.
        // (on_parameters applies them before the next codel.)
        io->max_wheel_speed.set(wanted.wheel_speed_max);
        io->max_wheel_accel.set(wanted.wheel_accel_max);
        io->max_pan_rate.set(wanted.pan_rate_max);
        return rt::Outcome::Ok();
      });
  spec.function<Empty, Empty>("ResetOdometry", "odometry pose back to (0, 0, 0)",
                              [](rt::Context& ctx, const Empty&, Empty&) {
                                base(ctx).driver.reset_odometry();
                                return rt::Outcome::Ok();
                              });
  spec.function<Empty, hibre::text_t>(
      "Statistics", "inputs seen and ignored as not finite, the robot in force, as JSON",
      [io](rt::Context& ctx, const Empty&, hibre::text_t& out) {
        const State& s = base(ctx);
        out.text = nlohmann::json{{"commands", io->command.count() + io->goal_command.count()},
                                  {"bad_commands", s.bad_commands},
                                  {"encoders", io->encoders.count()},
                                  {"bad_encoders", s.bad_encoders},
                                  {"robot", s.driver.geometry().name},
                                  {"config_error", s.config_error}}
                       .dump();
        return rt::Outcome::Ok();
      });
  spec.activity<SetVelocity>("SetVelocity",
                             "drive at (v, w) and pan at pan_rate for duration_s, then stop (ramped); "
                             "DONE at rest, with the odometry")
      .raises({kDisabled, kLimit, kStopped});
  spec.every_period([io](rt::Context& ctx) { every_period(ctx, *io); });
  return spec;
}

}  // namespace hibre::base
