#pragma once
// The loop of a module that is its own clock, such as the simulator: its task
// steps the world by one period and publishes what the hardware measured, so
// time is what the module makes, not what a clock tells it.
//
// Each step runs the module's task at the next time (one period on), then,
// in lockstep, ticks the other modules with that time and waits for their
// acks (LockstepClock); on the wall clock, it waits until that time has come
// in real time, serving requests meanwhile. The module's services, status
// and inputs work as in any module: its inputs (hardware commands, which have
// no poster header) are seen by the next period as soon as they arrive.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "runtime/bus.hpp"
#include "runtime/lockstep.hpp"
#include "runtime/module.hpp"
#include "runtime/spec.hpp"

namespace hibre::rt {

struct ClockSourceOptions {
  bool lockstep = true;                 // false: real time
  std::vector<std::string> modules;     // lockstep: the modules that acknowledge ticks
  int64_t end_utime = std::numeric_limits<int64_t>::max();  // stop once time reaches it
  std::function<bool()> done;           // optional: stop when it says so (e.g. a Stop service)
  double ack_timeout_s = LockstepOptions{}.ack_timeout_s;
  double startup_timeout_s = LockstepOptions{}.startup_timeout_s;
};

struct ClockSourceResult {
  int64_t utime = 0;    // the time reached
  double wall_s = 0;    // real time the loop took
  std::string why;      // why it stopped
};

// Runs `spec` as a module on `bus` and as the clock source, one period
// (spec.period_s()) per step, until the end time, done(), or SIGINT/SIGTERM
// (Module::install_signal_handlers). Its activities end as at any shutdown.
ClockSourceResult run_clock_source(ModuleSpec& spec, Bus& bus, const ModuleOptions& module_options,
                                   const ClockSourceOptions& options);

}  // namespace hibre::rt
