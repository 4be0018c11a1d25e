#pragma once
// Context: what a codel sees of its module: its name, the clock, the
// parameters and the module's state. Inputs, posters and outputs are reached
// through their typed handles (ports.hpp). No LCM in sight.
#include <any>
#include <typeinfo>
#include <cstdint>
#include <memory>
#include <string>

#include "runtime/parameters.hpp"
#include "runtime/ports.hpp"

namespace hibre::rt {

// Aborts with a message: ctx.state<S>() with an S that is not the declared one.
[[noreturn]] void wrong_state_type(const std::string& module, const char* wanted);

class Context {
 public:
  Context(std::string module, Parameters& params) : module_(std::move(module)), params_(params) {}

  const std::string& module() const { return module_; }
  int64_t now_utime() const { return now_utime_; }
  double now_s() const { return static_cast<double>(now_utime_) * 1e-6; }
  double period_s() const { return period_s_; }
  // The time since the previous step, at most the period: the period in
  // lockstep and on the wall clock's periods, less for a step that an input
  // triggered (ModuleSpec::trigger). A rate or acceleration limit counts on it.
  double step_s() const { return step_s_ < 0 ? period_s_ : step_s_; }
  Parameters& params() { return params_; }
  const Parameters& params() const { return params_; }

  // The module's own state (ModuleSpec::state<S>), shared by its codels. S is
  // checked against the declared type: std::any, not a cast.
  template <class S>
  S& state() {
    auto* s = std::any_cast<std::shared_ptr<S>>(&state_);
    if (!s || !*s) wrong_state_type(module_, typeid(S).name());
    return **s;
  }

  // For the runtime.
  void set_time(int64_t utime) { now_utime_ = utime; }
  void set_period(double s) { period_s_ = s; }
  void set_step(double s) { step_s_ = s; }
  void set_state(std::any s) { state_ = std::move(s); }

 private:
  std::string module_;
  Parameters& params_;
  int64_t now_utime_ = 0;
  double period_s_ = 0;
  double step_s_ = -1;  // < 0: a period (lockstep, run_period by hand)
  std::any state_;
};

}  // namespace hibre::rt
