#pragma once
// Activities: services that run over several periods of the module's task, as
// small explicit state machines. The runtime calls start() once (before the
// request is ACCEPTED; an error there is an ERROR reply), then step() once per
// period until it returns Done or Fail. stop() is called when the activity is
// interrupted by another request, aborted, or the module shuts down: it must
// leave the module in a safe end state (e.g. a zero command) and cannot fail.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/bus.hpp"
#include "runtime/outcome.hpp"

namespace hibre::rt {

class Context;

struct Step {
  enum class Kind { Continue, Done, Fail };
  Kind kind = Kind::Continue;
  Outcome error;
  static Step Continue() { return {}; }
  static Step Done() { return {Kind::Done, {}}; }
  static Step Fail(std::string exception, std::string message) {
    return {Kind::Fail, Outcome::Error(std::move(exception), std::move(message))};
  }
};

class ActivityBase {
 public:
  virtual ~ActivityBase() = default;
  virtual Step step(Context& ctx) = 0;
  virtual void stop(Context& /*ctx*/) {}
  // The state name shown in the status poster, e.g. "moving".
  virtual std::string state() const = 0;
  virtual std::vector<uint8_t> encoded_output() const = 0;
  // Set by the runtime before start(): the typed input, already decoded.
  virtual bool decode_input(const uint8_t* data, size_t size) = 0;
  virtual Outcome start_erased(Context& ctx) = 0;
};

// Base of a typed activity: In and Out are lcm-gen types. Derive and override
// start (optional), step, state and (optional) stop; fill `output` before Done.
template <class In, class Out>
class Activity : public ActivityBase {
 public:
  using Input = In;
  using Output = Out;

  virtual Outcome start(Context& /*ctx*/) { return Outcome::Ok(); }

  std::vector<uint8_t> encoded_output() const final { return encode(output); }
  bool decode_input(const uint8_t* data, size_t size) final { return decode(data, size, input); }
  Outcome start_erased(Context& ctx) final { return start(ctx); }

 protected:
  In input{};
  Out output{};
};

}  // namespace hibre::rt
