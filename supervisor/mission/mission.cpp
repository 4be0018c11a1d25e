#include "mission/mission.hpp"

namespace hibre::mission {

const char* to_string(ClockMode mode) { return mode == ClockMode::sim ? "sim" : "wall"; }

const char* to_string(RestartSpec::When when) {
  switch (when) {
    case RestartSpec::When::never:
      return "never";
    case RestartSpec::When::on_failure:
      return "on_failure";
    case RestartSpec::When::always:
      return "always";
  }
  return "?";
}

const ModuleSpec* Mission::module(const std::string& module_name) const {
  for (const auto& m : modules)
    if (m.name == module_name) return &m;
  return nullptr;
}

}  // namespace hibre::mission
