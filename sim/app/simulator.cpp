#include "app/simulator.hpp"

#include <cmath>
#include <stdexcept>

#include "robot/kinematics.hpp"
#include "world/collision.hpp"
#include "world/to_scene.hpp"

namespace hibre::sim {

namespace {
int64_t period_us(double rate_hz) { return static_cast<int64_t>(std::llround(1e6 / rate_hz)); }

std::string describe(const world::ObstacleRef& r) {
  return std::string(r.kind == world::ObstacleRef::Kind::circle ? "circle " : "polygon ") +
         std::to_string(r.index);
}
}  // namespace

void validate(const SimConfig& c) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("sim config: '") + name + "' must be > 0, got " +
                                  std::to_string(v));
  };
  positive(c.dt, "dt");
  positive(c.laser_rate_hz, "laser_rate_hz");
  if (!(c.camera_rate_hz >= 0) || !std::isfinite(c.camera_rate_hz))
    throw std::invalid_argument("sim config: 'camera_rate_hz' must be >= 0");
  if (!(c.slip_std >= 0) || !std::isfinite(c.slip_std))
    throw std::invalid_argument("sim config: 'slip_std' must be >= 0");
  positive(c.motor_timeout_s, "motor_timeout_s");
  positive(c.motor_accel_window_s, "motor_accel_window_s");
  world::validate(c.laser);
  render::validate(c.camera);
  render::validate(c.render);
}

namespace {
const SimConfig& validated(const SimConfig& c) {
  validate(c);
  return c;
}
}  // namespace

Simulator::Simulator(world::World w, SimConfig config)
    : world_(std::move(w)),
      config_(validated(config)),
      map_(world::build_obstacle_map(world_)),
      scene_(world::to_scene(world_)),
      laser_([&] {
        world::LaserConfig lc = config.laser;
        lc.seed = config.seed;
        return lc;
      }()),
      slip_(1.0, config.slip_std, config.seed + 1),
      motors_(motor_limits(world_.robot.geometry, config.motor_accel_window_s, config.motor_timeout_s)) {
  state_.x = world_.robot.start.x;
  state_.y = world_.robot.start.y;
  state_.theta = world_.robot.start.theta;
  state_.pan = world_.robot.start_pan;
  previous_ = state_;
  // The first reading comes one period in, so that a rate of N Hz gives N per second.
  next_laser_us_ = period_us(config_.laser_rate_hz);
  next_camera_us_ = config_.camera_rate_hz > 0 ? period_us(config_.camera_rate_hz) : 0;
  if (world::collides(map_, world_.robot.geometry.footprint, state_.pose()))
    throw std::invalid_argument("world '" + world_.name + "': the robot's start pose collides");
}

bool Simulator::set_command(const robot::WheelCommand& q) { return motors_.command(q, utime_); }

Simulator::Due Simulator::step() {
  const double dt = config_.dt;
  previous_ = state_;
  if (!(collided_ && config_.stop_on_collision)) {
    const world::Slip slip = config_.slip_std > 0 ? slip_.draw() : world::Slip{};
    applied_ = motors_.step(utime_, dt);
    state_ = world::integrate(world_.robot.geometry, state_, applied_, dt, slip);
    if (auto hit = world::first_collision(map_, world_.robot.geometry.footprint, state_.pose())) {
      if (!collided_) collided_with_ = describe(*hit);
      collided_ = true;
    }
  } else {
    applied_ = {};
  }
  ++steps_;
  utime_ = static_cast<int64_t>(std::llround(static_cast<double>(steps_) * dt * 1e6));
  Due due;
  if (utime_ >= next_laser_us_) {
    sweep_laser();
    next_laser_us_ += period_us(config_.laser_rate_hz);
    due.laser = true;
  }
  if (config_.camera_rate_hz > 0 && utime_ >= next_camera_us_) {
    render_frame();
    next_camera_us_ += period_us(config_.camera_rate_hz);
    due.camera = true;
  }
  return due;
}

void Simulator::sweep_laser() { laser_.scan(map_, state_.pose(), scan_); }

void Simulator::render_frame() {
  render::RenderOptions o = config_.render;
  o.noise_seed = config_.render.noise_seed + static_cast<uint64_t>(frames_++);
  const auto camera = robot::world_T_camera(world_.robot.geometry, state_.pose(), state_.pan);
  renderer_.render(scene_, camera, config_.camera, o, frame_);
}

Encoders Simulator::encoders() const {
  Encoders e;
  e.utime = utime_;
  e.right_wheel_angle = state_.wheel_ri;
  e.left_wheel_angle = state_.wheel_le;
  e.pan_angle = state_.pan;
  e.right_wheel_speed = applied_.q_ri;
  e.left_wheel_speed = applied_.q_le;
  e.pan_rate = (state_.pan - previous_.pan) / config_.dt;  // zero at a pan stop
  return e;
}

GroundTruth Simulator::truth() const {
  GroundTruth t;
  t.utime = utime_;
  t.state = state_;
  const double dt = config_.dt;
  t.v = std::hypot(state_.x - previous_.x, state_.y - previous_.y) / dt;
  const double heading = std::atan2(state_.y - previous_.y, state_.x - previous_.x);
  if (std::cos(heading - previous_.theta) < 0) t.v = -t.v;
  t.w = world::wrap_angle(state_.theta - previous_.theta) / dt;
  t.min_clearance = world::clearance(map_, world_.robot.geometry.footprint, state_.pose()).distance;
  t.collision = collided_;
  t.collided_with = collided_with_;
  if (!world_.targets.empty()) {
    const auto camera_T_world =
        robot::world_T_camera(world_.robot.geometry, state_.pose(), state_.pan).inverse();
    const auto plate = world::world_T_plate(world_.targets.front());
    for (const auto& d : world_.targets.front().dots) {
      // Dots are given as seen from the front; the plate's x is the viewer's left.
      const Eigen::Vector3d p = camera_T_world * (plate * Eigen::Vector3d(-d.centre.x(), d.centre.y(), 0));
      ProjectedPoint pp;
      if (p.z() > 1e-6) {
        pp.u = config_.camera.px * p.x() / p.z() + config_.camera.u0;
        pp.v = config_.camera.py * p.y() / p.z() + config_.camera.v0;
        pp.in_view = pp.u >= 0 && pp.v >= 0 && pp.u < config_.camera.width && pp.v < config_.camera.height;
      }
      t.points.push_back(pp);
    }
  }
  return t;
}

}  // namespace hibre::sim
