#pragma once
// What the sequencer does when a task ends with an exception: the module's
// own exception names (ERROR replies, e.g. `features_lost`) and two of the
// sequencer's: `timeout` (the task's time ran out) and `interrupted` (an
// INTERRUPTED reply).
#include <map>
#include <optional>
#include <string>

namespace hibre::mission {

struct ExceptionPolicy {
  enum class Action {
    abort,  // end the mission; its outcome is the exception's name
    skip,   // give up this task and go on with the next
    retry,  // send the request again, up to `retries` times, then do `then`
  };
  Action action = Action::abort;
  int retries = 0;              // with retry: >= 1
  Action then = Action::abort;  // with retry: abort or skip once retries are used up
};
const char* to_string(ExceptionPolicy::Action action);

// Exception name -> policy, with an optional `default` for the other names.
struct PolicyTable {
  std::map<std::string, ExceptionPolicy> by_exception;
  std::optional<ExceptionPolicy> fallback;  // the `default:` entry
};

// The policy for `exception` in a task: the task's entry for that name, else
// the task's default, else the mission's entry, else the mission's default,
// else abort.
ExceptionPolicy policy_for(const std::string& exception, const PolicyTable& task,
                           const PolicyTable& mission);

}  // namespace hibre::mission
