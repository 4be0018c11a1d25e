#pragma once
// The simulator as a module ("sim"), like the others: its declaration
// (parameters, services, the hardware's input and outputs) in make_sim_spec(),
// its task a codel that steps the world by one period. It plays the robot's
// hardware (motors in, encoders, laser sweeps and camera frames out, on
// HIBRE_HW/*), publishes the ground truth on HIBRE_SIM/truth (for evaluation
// only), and runs as the clock source (rt::run_clock_source): in lockstep its
// steps are the ticks. `hibre status`, `list` and `call` reach it.
#include <memory>

#include <hibre/hw_laser_t.hpp>
#include <hibre/image_t.hpp>

#include "app/simulator.hpp"
#include "runtime/spec.hpp"

namespace hibre::sim {

inline const char* const kMotorsChannel = "HIBRE_HW/motors";
inline const char* const kEncodersChannel = "HIBRE_HW/encoders";
inline const char* const kLaserChannel = "HIBRE_HW/laser";
inline const char* const kCameraChannel = "HIBRE_HW/camera";
inline const char* const kTruthChannel = "HIBRE_SIM/truth";

// What the sim's codels share.
struct SimState {
  std::unique_ptr<Simulator> sim;  // made once the world and the parameters are known
  bool stop_requested = false;     // the Stop service
  bool reported_collision = false;
  std::string camera_format = "png";  // parameter camera_format: "png" or "gray8"
  // Reused from step to step: a camera frame is 300 kB.
  hibre::hw_laser_t laser{};
  hibre::image_t image{};
};

// The module's declaration: parameters (step, rates, camera intrinsics,
// noise, slip, seed, the motors' timeout), services GetTruth and Stop, the
// motors' input and the hardware's and the truth's outputs, and the codel
// that steps the world.
rt::ModuleSpec make_sim_spec();

// The simulator's configuration from the spec's parameters.
SimConfig config_from_parameters(const rt::Parameters& p);

// Builds the simulator of `world` with the spec's parameters and sets the
// spec's period to its step. Throws strict_yaml::Error or std::invalid_argument.
void prepare_simulator(rt::ModuleSpec& spec, const std::string& world_file);

// The process: rt::module_main with the simulator's own options (--world,
// --duration, --modules), run as the clock source.
int sim_main(rt::ModuleSpec& spec, int argc, char** argv);

}  // namespace hibre::sim
