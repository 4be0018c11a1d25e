#include "mission/mission.hpp"

#include "mission/mission_error.hpp"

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

void check_point_counts(const Mission& m) {
  // The tracker's count: the n_dots of its Track tasks (the last one wins
  // when several disagree, as it does at run time).
  std::optional<int64_t> dots;
  std::string dots_task;
  for (size_t i = 0; i < m.tasks.size(); ++i) {
    const auto it = m.tasks[i].request.args.find("n_dots");
    if (it != m.tasks[i].request.args.end() && it->is_number_integer()) {
      dots = it->get<int64_t>();
      dots_task = "tasks[" + std::to_string(i) + "] (" + m.tasks[i].name + ")";
    }
  }
  for (size_t i = 0; i < m.tasks.size(); ++i) {
    const auto it = m.tasks[i].request.args.find("s_star_px");
    if (it == m.tasks[i].request.args.end() || !it->is_array()) continue;
    const std::string what = "tasks[" + std::to_string(i) + "].args.s_star_px";
    if (it->empty())
      throw MissionError(m.tasks[i].where, what + ": bad argument: no desired point (the servo "
                                                  "needs one [u, v] per tracked dot)");
    if (dots && static_cast<int64_t>(it->size()) != *dots)
      throw MissionError(m.tasks[i].where,
                         what + ": bad argument: " + std::to_string(it->size()) +
                             " desired points, but " + dots_task + " tracks " +
                             std::to_string(*dots) + " dots (n_dots): the servo needs one "
                             "desired point per tracked dot");
  }
}

}  // namespace hibre::mission
