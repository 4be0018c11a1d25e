#pragma once
// The simulator process: plays the robot's hardware (motors in, encoders,
// laser sweeps and camera frames out, on HIBRE_HW/*), publishes the ground
// truth on HIBRE_SIM/truth (for evaluation only), and is the lockstep clock
// source in `sim` mode. It is also a module ("sim") with parameters, services
// and a status poster, so that `hibre status`, `list` and `call` reach it.
#include "simulator.hpp"
#include "spec.hpp"

namespace hibre::sim {

inline const char* const kMotorsChannel = "HIBRE_HW/motors";
inline const char* const kEncodersChannel = "HIBRE_HW/encoders";
inline const char* const kLaserChannel = "HIBRE_HW/laser";
inline const char* const kCameraChannel = "HIBRE_HW/camera";
inline const char* const kTruthChannel = "HIBRE_SIM/truth";

// What the sim's codels share.
struct SimState {
  Simulator* sim = nullptr;
  bool stop_requested = false;
};

// The module's declaration: parameters (rates, camera intrinsics, noise,
// slip, seed, ...), services GetTruth and Stop.
rt::ModuleSpec make_sim_spec();

// The simulator's configuration from the spec's parameters.
SimConfig config_from_parameters(const rt::Parameters& p);

}  // namespace hibre::sim
