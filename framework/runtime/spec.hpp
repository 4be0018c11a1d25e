#pragma once
// ModuleSpec: the one declarative place of a module, like a GenoM .gen file:
// its parameters, services (functions and activities, their typed input and
// output, which services each interrupts, which exceptions each raises),
// posters, inputs (posters of other modules it reads), exceptions, and the
// period of its task. `--help` and `--interface` print it.
#include <any>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/activity.hpp"
#include "runtime/context.hpp"
#include "runtime/bus.hpp"
#include "runtime/outcome.hpp"
#include "runtime/parameters.hpp"
#include "runtime/ports.hpp"

namespace hibre::rt {

class Context;

struct ServiceSpec {
  std::string name;
  std::string doc;
  bool is_activity = false;
  std::string input_type;   // LCM type name, e.g. "hibre.abort_t"
  std::string output_type;
  std::vector<std::string> interrupt_list;  // services it interrupts when it starts
  std::vector<std::string> exception_list;  // declared exceptions it may raise

  // Type-erased codels. A function decodes, runs and encodes its output; an
  // activity's factory makes a fresh instance (the runtime decodes its input).
  std::function<Outcome(Context&, const uint8_t*, size_t, std::vector<uint8_t>&)> run_function;
  std::function<std::unique_ptr<ActivityBase>()> make_activity;

  // Chaining, so that the declaration reads as one statement.
  ServiceSpec& interrupts(std::vector<std::string> services) {
    interrupt_list = std::move(services);
    return *this;
  }
  ServiceSpec& raises(std::vector<std::string> exceptions) {
    exception_list = std::move(exceptions);
    return *this;
  }
};

struct PosterSpec {
  std::string name;
  std::string type;
  std::string doc;
  std::shared_ptr<SenderPort> port;  // bound to HIBRE/<module>/<name> by the Module
};

// A fixed-channel output (not a poster of HIBRE/<module>/...), e.g. a driver's
// command to the hardware on HIBRE_HW/motors. Remappable like inputs.
struct OutputSpec {
  std::string name;
  std::string type;
  std::string default_channel;
  std::string doc;
  std::shared_ptr<SenderPort> port;
};

struct InputSpec {
  std::string name;
  std::string type;
  std::string default_channel;
  std::string doc;
  std::shared_ptr<InputPortBase> port;  // decodes and keeps the latest value
  bool triggers = false;                // a new message runs the task's step at once (wall clock)
};

class ModuleSpec {
 public:
  ModuleSpec(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  ModuleSpec& period(double seconds) {
    period_s_ = seconds;
    return *this;
  }
  // A parameter, untyped: read it with ctx.params() (prefer param<T>).
  ModuleSpec& parameter(std::string name, ParamType type, nlohmann::json default_value,
                        std::string doc, Validator validator = {}) {
    params_->declare({std::move(name), type, std::move(default_value), std::move(doc),
                      std::move(validator)});
    return *this;
  }
  // A typed parameter: T is bool, double, int, int64_t or std::string.
  template <class T>
  Param<T> param(std::string name, T default_value, std::string doc, Validator validator = {}) {
    params_->declare({name, param_type_of<T>(), default_value, std::move(doc), std::move(validator)});
    return Param<T>(params_, std::move(name));
  }
  // A codel run when parameters changed (and before the first codel): the
  // module configures its core there, once per change. The runtime checks
  // before every codel (period, function, activity start).
  ModuleSpec& on_parameters(std::function<void(Context&)> fn) {
    on_parameters_ = std::move(fn);
    return *this;
  }
  ModuleSpec& exception(std::string name, std::string doc) {
    exceptions_.push_back({std::move(name), std::move(doc)});
    return *this;
  }
  // A poster: HIBRE/<module>/<name>, published with Poster<T>::publish.
  template <class T>
  Poster<T> poster(std::string name, std::string doc) {
    check_new_port(name);
    auto port = std::make_shared<SenderPort>();
    port->name = name;
    port->type = lcm_type_name<T>();
    posters_.push_back({std::move(name), lcm_type_name<T>(), std::move(doc), port});
    return Poster<T>(port);
  }
  // An input: another module's poster or hardware data, read with Input<T>.
  template <class T>
  Input<T> input(std::string name, std::string default_channel, std::string doc) {
    check_new_port(name);
    auto port = std::make_shared<InputPort<T>>(name, lcm_type_name<T>());
    inputs_.push_back({std::move(name), lcm_type_name<T>(), std::move(default_channel), std::move(doc), port});
    return Input<T>(port);
  }
  // Declares that a new message on `in` runs the task's step (the
  // every-period codel, then the running activities) at once, as a GenoM3
  // codel woken by a port update or an rclcpp subscription callback: so a
  // chain of modules passes a scan on in microseconds, not a period per hop.
  // Wall clock only: the period stays the upper bound on the time between
  // two steps (watchdogs), and one step runs at a time (messages that come
  // during a step trigger one step after it). In lockstep (sim) the step runs
  // on its period's ticks as without a trigger, so runs stay repeatable.
  template <class T>
  ModuleSpec& trigger(const Input<T>& in) {
    mark_trigger(in.port().get(), in.name());
    return *this;
  }
  // An output on a fixed channel, sent with Output<T>::send.
  template <class T>
  Output<T> output(std::string name, std::string default_channel, std::string doc) {
    check_new_port(name);
    auto port = std::make_shared<SenderPort>();
    port->name = name;
    port->type = lcm_type_name<T>();
    outputs_.push_back({std::move(name), lcm_type_name<T>(), std::move(default_channel), std::move(doc), port});
    return Output<T>(port);
  }

  // A function: answers at once. fn(ctx, input, output) -> Outcome.
  template <class In, class Out>
  ServiceSpec& function(std::string name, std::string doc,
                        std::function<Outcome(Context&, const In&, Out&)> fn) {
    ServiceSpec s;
    s.name = std::move(name);
    s.doc = std::move(doc);
    s.input_type = lcm_type_name<In>();
    s.output_type = lcm_type_name<Out>();
    s.run_function = [fn](Context& ctx, const uint8_t* data, size_t size,
                          std::vector<uint8_t>& out) -> Outcome {
      In in{};
      if (!hibre::rt::decode(data, size, in))
        return Outcome::Error(exc::kBadPayload,
                              "payload is not a valid " + lcm_type_name<In>() + " message");
      Out output{};
      Outcome o = fn(ctx, in, output);
      if (o.ok) out = hibre::rt::encode(output);
      return o;
    };
    return add_service(std::move(s));
  }

  // An activity: A derives from Activity<In, Out>. make builds a fresh
  // instance per request (give it the handles it needs); without it, A is
  // default-constructed.
  template <class A>
  ServiceSpec& activity(std::string name, std::string doc,
                        std::function<std::unique_ptr<A>()> make = [] { return std::make_unique<A>(); }) {
    ServiceSpec s;
    s.name = std::move(name);
    s.doc = std::move(doc);
    s.is_activity = true;
    s.input_type = lcm_type_name<typename A::Input>();
    s.output_type = lcm_type_name<typename A::Output>();
    s.make_activity = [make]() -> std::unique_ptr<ActivityBase> { return make(); };
    return add_service(std::move(s));
  }

  // The module's state: one object, made with the spec, that every codel
  // reaches with ctx.state<S>() (checked against S).
  template <class S>
  ModuleSpec& state(std::shared_ptr<S> s) {
    state_ = s;
    typed_state_ = std::move(s);
    return *this;
  }
  const std::shared_ptr<void>& state_object() const { return state_; }
  const std::any& typed_state() const { return typed_state_; }
  // The state as S, or null when it is not an S: for a program that runs the
  // module's task by hand (prefer it to casting state_object()).
  template <class S>
  std::shared_ptr<S> state_as() const {
    const auto* s = std::any_cast<std::shared_ptr<S>>(&typed_state_);
    return s ? *s : nullptr;
  }

  // A codel run at every period before the activities (e.g. publish a poster).
  ModuleSpec& every_period(std::function<void(Context&)> fn) {
    every_period_ = std::move(fn);
    return *this;
  }

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  double period_s() const { return period_s_; }
  Parameters& params() { return *params_; }
  const Parameters& params() const { return *params_; }
  const std::vector<ServiceSpec>& services() const { return services_; }
  const ServiceSpec* find_service(const std::string& name) const;
  const std::vector<PosterSpec>& posters() const { return posters_; }
  const std::vector<InputSpec>& inputs() const { return inputs_; }
  const std::vector<OutputSpec>& outputs() const { return outputs_; }
  const std::vector<std::pair<std::string, std::string>>& exceptions() const { return exceptions_; }
  const std::function<void(Context&)>& every_period_codel() const { return every_period_; }
  const std::function<void(Context&)>& on_parameters_codel() const { return on_parameters_; }

  // Checks the declaration (interrupts and raises name declared services and
  // exceptions; the period is positive); aborts on a spec bug.
  void check() const;
  // The interface as JSON (for `--interface`, the Interface service, `hibre list`).
  nlohmann::json interface_json(const std::string& module_name) const;
  // The same, for people (for `--help`).
  std::string interface_text(const std::string& module_name) const;

 private:
  ServiceSpec& add_service(ServiceSpec s);
  void check_new_port(const std::string& name) const;  // aborts on a duplicate or reserved name
  void mark_trigger(const InputPortBase* port, const std::string& name);  // aborts unless it is ours

  std::string name_;
  std::string doc_;
  double period_s_ = 0.05;
  // Shared with the Param<T> handles, so that they outlive a move of the spec.
  std::shared_ptr<Parameters> params_ = std::make_shared<Parameters>();
  std::vector<ServiceSpec> services_;
  std::vector<PosterSpec> posters_;
  std::vector<InputSpec> inputs_;
  std::vector<OutputSpec> outputs_;
  std::vector<std::pair<std::string, std::string>> exceptions_;
  std::function<void(Context&)> every_period_;
  std::function<void(Context&)> on_parameters_;
  std::shared_ptr<void> state_;  // for a program that runs the module's task by hand (hibre-sim)
  std::any typed_state_;         // the same, as std::shared_ptr<S>
};

}  // namespace hibre::rt
