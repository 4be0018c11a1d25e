#include "app/sim_module.hpp"

#include <spdlog/spdlog.h>

#include <hibre/empty_t.hpp>
#include <hibre/ground_truth_t.hpp>
#include <hibre/hw_encoders_t.hpp>
#include <hibre/hw_motors_t.hpp>

#include "image_codec/image_codec.hpp"
#include "runtime/context.hpp"
#include "app/truth_message.hpp"
#include "world/world_file.hpp"

namespace hibre::sim {

namespace {

// The hardware's ports, held by the codel that steps the world.
struct Ports {
  rt::Input<hibre::hw_motors_t> motors;
  rt::Output<hibre::hw_encoders_t> encoders;
  rt::Output<hibre::hw_laser_t> laser;
  rt::Output<hibre::image_t> camera;
  rt::Output<hibre::ground_truth_t> truth;
};

// The task: one step of the world. The latest motor command is hardware data
// (no poster header): the motors get it at the step after it came, as they
// did when the simulator read its channel itself.
void step_world(rt::Context& ctx, const Ports& io) {
  SimState& st = ctx.state<SimState>();
  Simulator& sim = *st.sim;
  if (const hibre::hw_motors_t* m = io.motors.take_new())
    sim.set_command({m->q_ri, m->q_le, m->q_pan});  // not finite: refused, the motors keep the last
  const auto due = sim.step();
  const int64_t t = sim.utime();
  io.encoders.send(to_message(sim.encoders()));
  if (due.laser) {
    to_message(sim.laser_scan(), static_cast<float>(sim.config().laser.max_range), t, st.laser);
    io.laser.send(st.laser);
  }
  if (due.camera) {
    to_message(sim.frame(), t, st.camera_format, st.image);
    io.camera.send(st.image);
  }
  io.truth.send(to_message(sim.truth()));
  if (sim.collided() && !st.reported_collision) {
    st.reported_collision = true;
    spdlog::warn("hibre-sim: COLLISION at t={:.3f} s with {}", static_cast<double>(t) * 1e-6,
                 sim.truth().collided_with);
  }
}

}  // namespace

rt::ModuleSpec make_sim_spec() {
  using rt::ParamType;
  namespace v = rt::validators;
  rt::ModuleSpec spec("sim", "the simulator: the robot's hardware and its world");
  spec.state(std::make_shared<SimState>());
  // The period is the step (parameter dt), set once the parameters are known.
  spec.period(0.005)
      .parameter("dt", ParamType::Number, 0.005, "simulated seconds per step (the task's period, a lockstep tick)",
                 v::in_range(1e-4, 0.1))
      .parameter("laser_rate_hz", ParamType::Number, 40.0, "laser sweeps per second",
                 v::in_range(0.1, 1000))
      .parameter("laser_noise_std", ParamType::Number, 0.01, "laser range noise (m)",
                 v::in_range(0, 1))
      .parameter("camera_rate_hz", ParamType::Number, 10.0, "camera frames per second (0: none)",
                 v::in_range(0, 1000))
      // PNG by default: a frame of a few kB instead of 300 kB on the bus (every
      // socket of the group copies it) and in the log, for ~0.5 ms of encoding
      // (docs/performance.md measures both ways).
      .parameter("camera_format", ParamType::String, std::string(image_codec::kPng),
                 "how frames are sent: png (lossless, compressed) or gray8 (raw)",
                 v::one_of({image_codec::kPng, image_codec::kGray8}))
      .parameter("camera_px", ParamType::Number, 600.0, "focal length in pixels, x", v::positive())
      .parameter("camera_py", ParamType::Number, 600.0, "focal length in pixels, y", v::positive())
      .parameter("camera_u0", ParamType::Number, 320.0, "principal point u (px)", v::in_range(0, 4096))
      .parameter("camera_v0", ParamType::Number, 240.0, "principal point v (px)", v::in_range(0, 4096))
      .parameter("image_noise", ParamType::Number, 0.0, "Gaussian pixel noise (gray levels)",
                 v::in_range(0, 100))
      .parameter("image_blur", ParamType::Number, 0.0, "Gaussian blur sigma (px)", v::in_range(0, 20))
      .parameter("slip_std", ParamType::Number, 0.0, "wheel slip: ground speed factor ~ N(1, std)",
                 v::in_range(0, 0.5))
      // The generators take 32-bit seeds: a negative or larger seed would wrap.
      .parameter("seed", ParamType::Integer, 1, "seed of slip, laser and image noise (0 to 2^32 - 1)",
                 v::in_range(0, 4294967295.0))
      .parameter("stop_on_collision", ParamType::Boolean, true,
                 "a collision freezes the robot (the run has failed)")
      .parameter("motor_timeout_s", ParamType::Number, 0.5,
                 "the motors' own safety: no command for this long stops them", v::positive())
      .parameter("motor_accel_window_s", ParamType::Number, 0.01,
                 "the motors follow a speed step of wheel_accel_max times this at once, and ramp "
                 "beyond (a driver's period; sim/app/motors.hpp)",
                 v::in_range(1e-4, 1));
  Ports io{
      spec.input<hibre::hw_motors_t>("motors", kMotorsChannel,
                                     "the motor command (joint velocities), applied within the "
                                     "robot's speed, acceleration and pan rate limits"),
      spec.output<hibre::hw_encoders_t>("encoders", kEncodersChannel, "joint angles and speeds, every step"),
      spec.output<hibre::hw_laser_t>("laser", kLaserChannel, "laser sweeps, at laser_rate_hz"),
      spec.output<hibre::image_t>("camera", kCameraChannel, "camera frames, at camera_rate_hz"),
      spec.output<hibre::ground_truth_t>("truth", kTruthChannel,
                                         "the ground truth, every step (evaluation only: no module reads it)")};
  spec.every_period([io](rt::Context& ctx) { step_world(ctx, io); });
  spec.function<hibre::empty_t, hibre::ground_truth_t>(
      "GetTruth", "the ground truth now (for evaluation and tests, never for modules)",
      [](rt::Context& ctx, const hibre::empty_t&, hibre::ground_truth_t& out) {
        out = to_message(ctx.state<SimState>().sim->truth());
        return rt::Outcome::Ok();
      });
  spec.function<hibre::empty_t, hibre::empty_t>(
      "Stop", "end the simulation (the process exits)",
      [](rt::Context& ctx, const hibre::empty_t&, hibre::empty_t&) {
        ctx.state<SimState>().stop_requested = true;
        return rt::Outcome::Ok();
      });
  return spec;
}

SimConfig config_from_parameters(const rt::Parameters& p) {
  SimConfig c;
  c.dt = p.number("dt");
  c.laser_rate_hz = p.number("laser_rate_hz");
  c.laser.noise_std = p.number("laser_noise_std");
  c.camera_rate_hz = p.number("camera_rate_hz");
  c.camera.px = p.number("camera_px");
  c.camera.py = p.number("camera_py");
  c.camera.u0 = p.number("camera_u0");
  c.camera.v0 = p.number("camera_v0");
  c.render.noise_sigma = p.number("image_noise");
  c.render.blur_sigma = p.number("image_blur");
  c.slip_std = p.number("slip_std");
  c.seed = static_cast<uint32_t>(p.integer("seed"));
  c.render.noise_seed = static_cast<uint64_t>(p.integer("seed")) * 1000003ULL;
  c.stop_on_collision = p.boolean("stop_on_collision");
  c.motor_timeout_s = p.number("motor_timeout_s");
  c.motor_accel_window_s = p.number("motor_accel_window_s");
  return c;
}

void prepare_simulator(rt::ModuleSpec& spec, const std::string& world_file) {
  SimState& st = *spec.state_as<SimState>();
  st.sim = std::make_unique<Simulator>(world::load_world(world_file), config_from_parameters(spec.params()));
  spec.period(st.sim->config().dt);
  st.camera_format = spec.params().string("camera_format");
}

}  // namespace hibre::sim
