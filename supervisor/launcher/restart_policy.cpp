#include "launcher/restart_policy.hpp"

#include <cmath>
#include <string>

#include "launcher/launch_error.hpp"

namespace hibre::launcher {

bool RestartPolicy::wants_restart(const ExitStatus& status) const {
  switch (when) {
    case When::never:
      return false;
    case When::on_failure:
      return !status.success();
    case When::always:
      return true;
  }
  return false;
}

std::chrono::milliseconds RestartPolicy::delay_before(int restart_index) const {
  // In double, so that a large index saturates at max_delay instead of overflowing.
  const double ms = static_cast<double>(initial_delay.count()) *
                    std::pow(factor, static_cast<double>(restart_index < 0 ? 0 : restart_index));
  const double capped = std::fmin(ms, static_cast<double>(max_delay.count()));
  return std::chrono::milliseconds(static_cast<long long>(std::llround(capped)));
}

void RestartPolicy::validate() const {
  if (max_restarts < 0)
    throw LaunchError("restart policy: max_restarts must be >= 0, got " +
                      std::to_string(max_restarts));
  if (initial_delay.count() < 0)
    throw LaunchError("restart policy: initial_delay must be >= 0 ms, got " +
                      std::to_string(initial_delay.count()));
  if (max_delay < initial_delay)
    throw LaunchError("restart policy: max_delay (" + std::to_string(max_delay.count()) +
                      " ms) is less than initial_delay (" + std::to_string(initial_delay.count()) +
                      " ms)");
  if (!(factor >= 1.0) || !std::isfinite(factor))
    throw LaunchError("restart policy: factor must be a finite number >= 1, got " +
                      std::to_string(factor));
}

const char* to_string(RestartPolicy::When when) {
  switch (when) {
    case RestartPolicy::When::never:
      return "never";
    case RestartPolicy::When::on_failure:
      return "on_failure";
    case RestartPolicy::When::always:
      return "always";
  }
  return "?";
}

}  // namespace hibre::launcher
