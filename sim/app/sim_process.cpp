// hibre-sim's process: rt::module_main (the options, parameters and signals of
// every module) with the simulator's own options, and the module run as the
// clock source. The command line is the one the supervisor has always used
// (supervisor/run/run_plan.cpp): --world W --clock sim|wall --modules a,b
// --duration S --params JSON.
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "runtime/clock_source.hpp"
#include "runtime/module_main.hpp"
#include "app/sim_module.hpp"

namespace hibre::sim {

namespace {

// Started alone, the simulator is a lockstep clock source (the supervisor
// always says which).
constexpr const char* kDefaultClock = "sim";

struct Options {
  std::string world;
  std::vector<std::string> modules;
  double duration = 0;  // 0 = until stopped
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

int run(const Options& o, rt::ModuleSpec& spec, rt::Bus& bus, const rt::ModuleOptions& mo) {
  SimState& st = *spec.state_as<SimState>();
  const Simulator& sim = *st.sim;
  const bool lockstep = mo.clock == rt::ClockMode::Sim;
  spdlog::info("hibre-sim: world '{}' ({}), {} clock, dt {:.4g} s, waiting for [{}]", sim.world().name,
               o.world, lockstep ? "sim" : "wall", sim.config().dt, joined(o.modules));
  rt::ClockSourceOptions co;
  co.lockstep = lockstep;
  co.modules = o.modules;
  if (o.duration > 0) co.end_utime = static_cast<int64_t>(o.duration * 1e6);
  co.done = [&st] { return st.stop_requested; };
  const rt::ClockSourceResult r = rt::run_clock_source(spec, bus, mo, co);
  const double t = static_cast<double>(sim.utime()) * 1e-6;
  spdlog::info("hibre-sim: ended at t={:.3f} s after {:.3f} s wall (real-time factor {:.1f}), {}{}", t,
               r.wall_s, t / std::max(r.wall_s, 1e-9), r.why, sim.collided() ? ", after a COLLISION" : "");
  return 0;
}

}  // namespace

int sim_main(rt::ModuleSpec& spec, int argc, char** argv) {
  auto o = std::make_shared<Options>();
  rt::MainExtension ext;
  ext.default_clock = kDefaultClock;
  ext.add_options = [o](CLI::App& app) {
    app.description("hibre-sim: the simulator (the robot's hardware and its world)");
    app.get_option("--clock")
        ->description("sim: the lockstep clock source (the --modules acknowledge its ticks); wall: real time")
        ->default_str(kDefaultClock);
    app.add_option("--world", o->world, "world file (sim/worlds/*.yaml); required to run");
    app.add_option("--modules", o->modules, "lockstep: the modules to wait for, comma-separated")
        ->delimiter(',');
    app.add_option("--duration", o->duration, "simulated seconds to run (0: until stopped)")
        ->check(CLI::NonNegativeNumber);
  };
  ext.prepare = [o](rt::ModuleSpec& s) {
    if (o->world.empty()) throw std::runtime_error("--world is required: a world file (sim/worlds/*.yaml)");
    prepare_simulator(s, o->world);
    const SimState& st = *s.state_as<SimState>();
    for (const auto& w : st.sim->world().warnings) spdlog::warn("hibre-sim: {}", w);
  };
  ext.run = [o](rt::ModuleSpec& s, rt::Bus& bus, const rt::ModuleOptions& mo) { return run(*o, s, bus, mo); };
  return rt::module_main(spec, argc, argv, ext);
}

}  // namespace hibre::sim
