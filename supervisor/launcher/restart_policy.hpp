#pragma once
// When a process that ended on its own is started again, and after how long.
// The delay grows exponentially with each restart so that a module that
// crashes at once does not spin (procman's respawn back-off).
#include <chrono>

#include "launcher/exit_status.hpp"

namespace hibre::launcher {

struct RestartPolicy {
  enum class When {
    never,       // a process that ends stays ended
    on_failure,  // restart after a non-zero exit code or a signal
    always,      // restart after any end that was not asked for by stop()
  };
  When when = When::never;
  int max_restarts = 3;                          // restarts in the process's whole life
  std::chrono::milliseconds initial_delay{500};  // before the first restart
  std::chrono::milliseconds max_delay{10000};    // the back-off never exceeds this
  double factor = 2.0;                           // delay(k) = initial * factor^k, capped

  // Whether this end calls for a restart, ignoring the count.
  bool wants_restart(const ExitStatus& status) const;
  // Delay before restart number `restart_index` (0 for the first).
  std::chrono::milliseconds delay_before(int restart_index) const;
  // Throws LaunchError when a field is out of range (negative counts or
  // delays, factor < 1, max_delay < initial_delay).
  void validate() const;
};

const char* to_string(RestartPolicy::When when);

}  // namespace hibre::launcher
