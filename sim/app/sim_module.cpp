#include "sim_module.hpp"

#include <hibre/empty_t.hpp>
#include <hibre/ground_truth_t.hpp>

#include "context.hpp"
#include "truth_message.hpp"

namespace hibre::sim {

rt::ModuleSpec make_sim_spec() {
  using rt::ParamType;
  namespace v = rt::validators;
  rt::ModuleSpec spec("sim", "the simulator: the robot's hardware and its world");
  spec.state(std::make_shared<SimState>());
  spec.period(0.005)
      .parameter("dt", ParamType::Number, 0.005, "simulated seconds per step (lockstep tick)",
                 v::in_range(1e-4, 0.1))
      .parameter("laser_rate_hz", ParamType::Number, 40.0, "laser sweeps per second",
                 v::in_range(0.1, 1000))
      .parameter("laser_noise_std", ParamType::Number, 0.01, "laser range noise (m)",
                 v::in_range(0, 1))
      .parameter("camera_rate_hz", ParamType::Number, 10.0, "camera frames per second (0: none)",
                 v::in_range(0, 1000))
      .parameter("camera_px", ParamType::Number, 600.0, "focal length in pixels, x", v::positive())
      .parameter("camera_py", ParamType::Number, 600.0, "focal length in pixels, y", v::positive())
      .parameter("camera_u0", ParamType::Number, 320.0, "principal point u (px)", v::in_range(0, 4096))
      .parameter("camera_v0", ParamType::Number, 240.0, "principal point v (px)", v::in_range(0, 4096))
      .parameter("image_noise", ParamType::Number, 0.0, "Gaussian pixel noise (gray levels)",
                 v::in_range(0, 100))
      .parameter("image_blur", ParamType::Number, 0.0, "Gaussian blur sigma (px)", v::in_range(0, 20))
      .parameter("slip_std", ParamType::Number, 0.0, "wheel slip: ground speed factor ~ N(1, std)",
                 v::in_range(0, 0.5))
      .parameter("seed", ParamType::Integer, 1, "seed of slip, laser and image noise")
      .parameter("stop_on_collision", ParamType::Boolean, true,
                 "a collision freezes the robot (the run has failed)")
      .parameter("motor_timeout_s", ParamType::Number, 0.5,
                 "the motors' own safety: no command for this long stops them", v::positive());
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
  return c;
}

}  // namespace hibre::sim
