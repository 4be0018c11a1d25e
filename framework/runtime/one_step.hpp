#pragma once
// An activity of one step: it does one thing on the module's next period
// and is done. The wheel-commanding modules' Stop (avoid, servo) is one: a
// zero command, published by the periodic task as every command is, so
// that it interrupts the running activity and reaches the bus in the
// period's order, never from the request's handler.
//
//   spec.activity<rt::OneStep>("Stop", "a zero command; interrupts GotoGoal", [io] {
//     return std::make_unique<rt::OneStep>("stopping", [io](rt::Context&) { send_command(*io, 0, 0); });
//   }).interrupts({"GotoGoal"});
#include <functional>
#include <string>
#include <utility>

#include <hibre/empty_t.hpp>

#include "runtime/activity.hpp"

namespace hibre::rt {

class OneStep : public Activity<hibre::empty_t, hibre::empty_t> {
 public:
  // `state`: shown in the status poster while it runs ("stopping").
  OneStep(std::string state, std::function<void(Context&)> act)
      : state_(std::move(state)), act_(std::move(act)) {}
  Step step(Context& ctx) override {
    act_(ctx);
    return Step::Done();
  }
  std::string state() const override { return state_; }

 private:
  std::string state_;
  std::function<void(Context&)> act_;
};

}  // namespace hibre::rt
