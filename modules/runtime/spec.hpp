#pragma once
// ModuleSpec: the one declarative place of a module, like a GenoM .gen file:
// its parameters, services (functions and activities, their typed input and
// output, which services each interrupts, which exceptions each raises),
// posters, inputs (posters of other modules it reads), exceptions, and the
// period of its task. `--help` and `--interface` print it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "activity.hpp"
#include "context.hpp"
#include "bus.hpp"
#include "outcome.hpp"
#include "parameters.hpp"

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
};

// A fixed-channel output (not a poster of HIBRE/<module>/...), e.g. a driver's
// command to the hardware on HIBRE_HW/motors. Remappable like inputs.
struct OutputSpec {
  std::string name;
  std::string type;
  std::string default_channel;
  std::string doc;
};

struct InputSpec {
  std::string name;
  std::string type;
  std::string default_channel;
  std::string doc;
  // Decodes into a fresh shared value (null on failure) and gives its stamp:
  // header.utime for a poster with a header, else -1.
  std::function<std::shared_ptr<const void>(const uint8_t*, size_t, int64_t&)> decode;
};

// Qualified LCM type name, "hibre.request_t", of an lcm-gen type.
template <class T>
std::string lcm_type_name() {
  return std::string("hibre.") + T::getTypeName();
}

class ModuleSpec {
 public:
  ModuleSpec(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  ModuleSpec& period(double seconds) {
    period_s_ = seconds;
    return *this;
  }
  ModuleSpec& parameter(std::string name, ParamType type, nlohmann::json default_value,
                        std::string doc, Validator validator = {}) {
    params_.declare({std::move(name), type, std::move(default_value), std::move(doc),
                     std::move(validator)});
    return *this;
  }
  ModuleSpec& exception(std::string name, std::string doc) {
    exceptions_.push_back({std::move(name), std::move(doc)});
    return *this;
  }
  template <class T>
  ModuleSpec& poster(std::string name, std::string doc) {
    posters_.push_back({std::move(name), lcm_type_name<T>(), std::move(doc)});
    return *this;
  }
  template <class T>
  ModuleSpec& input(std::string name, std::string default_channel, std::string doc) {
    InputSpec in{std::move(name), lcm_type_name<T>(), std::move(default_channel), std::move(doc),
                 [](const uint8_t* data, size_t size, int64_t& stamp) -> std::shared_ptr<const void> {
                   auto msg = std::make_shared<T>();
                   if (!hibre::rt::decode(data, size, *msg)) return nullptr;
                   stamp = -1;
                   if constexpr (has_poster_header<T>::value) stamp = msg->header.utime;
                   return msg;
                 }};
    inputs_.push_back(std::move(in));
    return *this;
  }

  template <class T>
  ModuleSpec& output(std::string name, std::string default_channel, std::string doc) {
    outputs_.push_back({std::move(name), lcm_type_name<T>(), std::move(default_channel), std::move(doc)});
    return *this;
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

  // An activity: A derives from Activity<In, Out> and is default-constructible.
  template <class A>
  ServiceSpec& activity(std::string name, std::string doc) {
    ServiceSpec s;
    s.name = std::move(name);
    s.doc = std::move(doc);
    s.is_activity = true;
    s.input_type = lcm_type_name<typename A::Input>();
    s.output_type = lcm_type_name<typename A::Output>();
    s.make_activity = [] { return std::make_unique<A>(); };
    return add_service(std::move(s));
  }

  // The module's state: one object, made with the spec, that every codel
  // reaches with ctx.state<S>().
  template <class S>
  ModuleSpec& state(std::shared_ptr<S> s) {
    state_ = std::move(s);
    return *this;
  }
  const std::shared_ptr<void>& state_object() const { return state_; }

  // A codel run at every period before the activities (e.g. publish a poster).
  ModuleSpec& every_period(std::function<void(Context&)> fn) {
    every_period_ = std::move(fn);
    return *this;
  }

  const std::string& name() const { return name_; }
  const std::string& doc() const { return doc_; }
  double period_s() const { return period_s_; }
  Parameters& params() { return params_; }
  const Parameters& params() const { return params_; }
  const std::vector<ServiceSpec>& services() const { return services_; }
  const ServiceSpec* find_service(const std::string& name) const;
  const std::vector<PosterSpec>& posters() const { return posters_; }
  const std::vector<InputSpec>& inputs() const { return inputs_; }
  const std::vector<OutputSpec>& outputs() const { return outputs_; }
  const std::vector<std::pair<std::string, std::string>>& exceptions() const { return exceptions_; }
  const std::function<void(Context&)>& every_period_codel() const { return every_period_; }

  // Checks the declaration (interrupts and raises name declared services and
  // exceptions; the period is positive); aborts on a spec bug.
  void check() const;
  // The interface as JSON (for `--interface`, the Interface service, `hibre list`).
  nlohmann::json interface_json(const std::string& module_name) const;
  // The same, for people (for `--help`).
  std::string interface_text(const std::string& module_name) const;

 private:
  ServiceSpec& add_service(ServiceSpec s);

  std::string name_;
  std::string doc_;
  double period_s_ = 0.05;
  Parameters params_;
  std::vector<ServiceSpec> services_;
  std::vector<PosterSpec> posters_;
  std::vector<InputSpec> inputs_;
  std::vector<OutputSpec> outputs_;
  std::vector<std::pair<std::string, std::string>> exceptions_;
  std::function<void(Context&)> every_period_;
  std::shared_ptr<void> state_;
};

}  // namespace hibre::rt
