#include "runtime/clock_source.hpp"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

namespace hibre::rt {

ClockSourceResult run_clock_source(ModuleSpec& spec, Bus& bus, const ModuleOptions& module_options,
                                   const ClockSourceOptions& options) {
  // The module runs on no clock of its own (it would wait for ticks it makes):
  // its task is run here, one period per step. Its status says which clock
  // the run has.
  ModuleOptions mo = module_options;
  mo.clock = ClockMode::Wall;
  Module module(spec, bus, mo);
  module.set_clock_label(options.lockstep ? "sim" : "wall");

  const int64_t step_us = static_cast<int64_t>(std::llround(spec.period_s() * 1e6));
  LockstepOptions lo;
  lo.dt_us = step_us;
  lo.ack_timeout_s = options.ack_timeout_s;
  lo.startup_timeout_s = options.startup_timeout_s;
  std::optional<LockstepClock> clock;
  if (options.lockstep) clock.emplace(bus, options.modules, lo);

  ClockSourceResult result;
  const auto wall_start = std::chrono::steady_clock::now();
  int64_t t = 0;
  for (;;) {
    if (Module::stop_signalled()) {
      result.why = "stopped by a signal";
      break;
    }
    if (options.done && options.done()) {
      result.why = "stopped on request";
      break;
    }
    if (t >= options.end_utime) {
      result.why = "end time reached";
      break;
    }
    t += step_us;
    module.run_period(t);
    if (clock) {
      // A step no member needs a tick at is run without a barrier: what it
      // publishes (encoders, truth) is read at the next tick, as the
      // members would have read it then anyway. Only our own messages can
      // come in meanwhile (the members wait for a tick): drained.
      if (!clock->needed_at(t)) {
        bus.handle(0);
        continue;
      }
      for (const auto& dead : clock->step_to(t))
        spdlog::warn("hibre-{}: module '{}' stopped acknowledging ticks: declared dead", module.name(), dead);
      for (const auto& back : clock->take_readmitted())
        spdlog::warn("hibre-{}: module '{}' acknowledges ticks again: waited for again", module.name(), back);
      continue;
    }
    // Real time: sleep until this step's time has come, serving requests.
    const auto due_at = wall_start + std::chrono::microseconds(t);
    while (std::chrono::steady_clock::now() < due_at) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(due_at - std::chrono::steady_clock::now());
      bus.handle(static_cast<int>(std::max<int64_t>(0, left.count())));
    }
    bus.handle(0);
  }
  module.shutdown(result.why);
  result.utime = t;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace hibre::rt
