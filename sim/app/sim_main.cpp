// hibre-sim: the simulator process (see sim_module.hpp).
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <hibre/hw_motors_t.hpp>

#include "lockstep.hpp"
#include "module.hpp"
#include "module_main.hpp"
#include "sim_module.hpp"
#include "truth_message.hpp"
#include "world/world_file.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void hibre_sim_on_signal(int) { g_stop = true; }

struct Args {
  std::string world, clock = "sim", modules, url, params_json;
  std::vector<std::string> params;
  double duration = 0;  // 0 = until stopped
  bool print_interface = false;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string n; std::getline(ss, n, ',');)
    if (!n.empty()) out.push_back(n);
  return out;
}

int run(const Args& a, hibre::rt::ModuleSpec& spec) {
  using namespace hibre;
  rt::apply_parameters(spec.params(), a.params, a.params_json);
  world::World w = world::load_world(a.world);
  sim::Simulator simulator(w, sim::config_from_parameters(spec.params()));
  auto& shared = *std::static_pointer_cast<sim::SimState>(spec.state_object());
  shared.sim = &simulator;

  rt::Bus bus(a.url);
  const bool lockstep = a.clock == "sim";
  // The sim is a module for its services and status; its task is the physics
  // step, run here by hand, so the module itself runs on the wall clock.
  rt::Module module(spec, bus, rt::ModuleOptions{"sim", rt::ClockMode::Wall, {}});
  if (lockstep) module.set_clock_label("sim");

  hibre::hw_motors_t motors{};
  int64_t last_motor_utime = -1;  // sim time when the last command came
  bus.subscribe(sim::kMotorsChannel, [&](const rt::Message& m) {
    hibre::hw_motors_t cmd{};
    if (!rt::decode(m.data, m.size, cmd) || !std::isfinite(cmd.q_ri) || !std::isfinite(cmd.q_le) ||
        !std::isfinite(cmd.q_pan))
      return;  // the motors ignore a garbled command
    motors = cmd;
    last_motor_utime = simulator.utime();
  });

  rt::LockstepOptions lo;
  lo.dt_us = static_cast<int64_t>(std::llround(simulator.config().dt * 1e6));
  rt::LockstepClock clock(bus, split(a.modules), lo);

  std::signal(SIGINT, hibre_sim_on_signal);
  std::signal(SIGTERM, hibre_sim_on_signal);
  std::fprintf(stderr, "hibre-sim: world '%s' (%s), %s clock, dt %.4g s, waiting for [%s]\n",
               w.name.c_str(), a.world.c_str(), a.clock.c_str(), simulator.config().dt,
               a.modules.c_str());

  hibre::hw_laser_t laser{};
  hibre::image_t image{};
  const double motor_timeout_us = spec.params().number("motor_timeout_s") * 1e6;
  const auto wall_start = std::chrono::steady_clock::now();
  const int64_t end_us = a.duration > 0 ? static_cast<int64_t>(a.duration * 1e6) : INT64_MAX;
  bool reported_collision = false;
  while (!g_stop && !shared.stop_requested && simulator.utime() < end_us) {
    // The motors' own safety, below the base driver's watchdog.
    if (last_motor_utime < 0 ||
        static_cast<double>(simulator.utime() - last_motor_utime) > motor_timeout_us)
      simulator.set_command({});
    else
      simulator.set_command({motors.q_ri, motors.q_le, motors.q_pan});

    const auto due = simulator.step();
    const int64_t t = simulator.utime();
    bus.publish(sim::kEncodersChannel, sim::to_message(simulator.encoders()));
    if (due.laser) {
      sim::to_message(simulator.laser_scan(), static_cast<float>(simulator.config().laser.max_range), t, laser);
      bus.publish(sim::kLaserChannel, laser);
    }
    if (due.camera) {
      sim::to_message(simulator.frame(), t, image);
      bus.publish(sim::kCameraChannel, image);
    }
    bus.publish(sim::kTruthChannel, sim::to_message(simulator.truth()));
    if (simulator.collided() && !reported_collision) {
      reported_collision = true;
      std::fprintf(stderr, "hibre-sim: COLLISION at t=%.3f s with %s\n", static_cast<double>(t) * 1e-6,
                   simulator.truth().collided_with.c_str());
    }
    module.run_period(t);

    if (lockstep) {
      for (const auto& dead : clock.step())
        std::fprintf(stderr, "hibre-sim: module '%s' stopped acknowledging ticks: declared dead\n",
                     dead.c_str());
    } else {
      // Real time: sleep until this step's time has come, serving requests.
      const auto due_at = wall_start + std::chrono::microseconds(t);
      while (std::chrono::steady_clock::now() < due_at) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            due_at - std::chrono::steady_clock::now());
        bus.handle(static_cast<int>(std::max<int64_t>(0, left.count())));
      }
      bus.handle(0);
    }
  }
  module.shutdown("simulation ended");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::fprintf(stderr, "hibre-sim: ended at t=%.3f s after %.3f s wall (real-time factor %.1f)%s\n",
               static_cast<double>(simulator.utime()) * 1e-6, wall,
               static_cast<double>(simulator.utime()) * 1e-6 / std::max(wall, 1e-9),
               simulator.collided() ? ", after a COLLISION" : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto spec = hibre::sim::make_sim_spec();
  CLI::App app{"hibre-sim: the simulator (the robot's hardware and its world)", "hibre-sim"};
  Args a;
  app.add_option("--world", a.world, "world file (sim/worlds/*.yaml)")->required();
  app.add_option("--clock", a.clock, "sim: lockstep clock source; wall: real time")
      ->check(CLI::IsMember({"wall", "sim"}))
      ->capture_default_str();
  app.add_option("--modules", a.modules, "lockstep: the modules to wait for, comma-separated");
  app.add_option("--duration", a.duration, "simulated seconds to run (0: until stopped)");
  app.add_option("--param", a.params, "set a parameter: NAME=JSON (repeatable)");
  app.add_option("--params", a.params_json, "set parameters from a JSON object");
  app.add_option("--lcm-url", a.url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  app.add_flag("--interface", a.print_interface, "print the module's interface as JSON and exit");
  app.footer("\n" + spec.interface_text("sim") +
             "\nhardware channels: HIBRE_HW/motors (in), HIBRE_HW/encoders, HIBRE_HW/laser, "
             "HIBRE_HW/camera (out)\nground truth: HIBRE_SIM/truth (evaluation only)\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (a.print_interface) {
    std::cout << spec.interface_json("sim").dump(2) << "\n";
    return 0;
  }
  try {
    return run(a, spec);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre-sim: %s\n", e.what());
    return 2;
  }
}
