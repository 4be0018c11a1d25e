#include "mission/exception_policy.hpp"

namespace hibre::mission {

const char* to_string(ExceptionPolicy::Action action) {
  switch (action) {
    case ExceptionPolicy::Action::abort:
      return "abort";
    case ExceptionPolicy::Action::skip:
      return "skip";
    case ExceptionPolicy::Action::retry:
      return "retry";
  }
  return "?";
}

ExceptionPolicy policy_for(const std::string& exception, const PolicyTable& task,
                           const PolicyTable& mission) {
  if (auto it = task.by_exception.find(exception); it != task.by_exception.end()) return it->second;
  if (task.fallback) return *task.fallback;
  if (auto it = mission.by_exception.find(exception); it != mission.by_exception.end())
    return it->second;
  if (mission.fallback) return *mission.fallback;
  return ExceptionPolicy{};
}

}  // namespace hibre::mission
