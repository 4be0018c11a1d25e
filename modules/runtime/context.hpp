#pragma once
// Context: what a codel sees of its module: the clock, the parameters, the
// posters it publishes and the inputs it reads. No LCM in sight.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <type_traits>

#include <hibre/poster_header_t.hpp>

#include "bus.hpp"
#include "parameters.hpp"

namespace hibre::rt {

template <class T, class = void>
struct has_poster_header : std::false_type {};
template <class T>
struct has_poster_header<T, std::void_t<decltype(std::declval<T&>().header)>>
    : std::is_same<decltype(std::declval<T&>().header), hibre::poster_header_t> {};

class Context {
 public:
  struct InputSlot {
    std::shared_ptr<const void> value;
    int64_t stamp_utime = 0;  // module-clock time when it was received
    int64_t count = 0;
  };

  Context(std::string module, Bus& bus, Parameters& params)
      : module_(std::move(module)), bus_(bus), params_(params) {}

  const std::string& module() const { return module_; }
  int64_t now_utime() const { return now_utime_; }
  double now_s() const { return static_cast<double>(now_utime_) * 1e-6; }
  double period_s() const { return period_s_; }
  Parameters& params() { return params_; }

  // Publishes a poster on HIBRE/<module>/<name>, filling its header (sequence,
  // stamp, source) when it has one.
  template <class T>
  void publish(const std::string& poster, T& msg) {
    if constexpr (has_poster_header<T>::value) {
      msg.header.sequence = ++sequences_[poster];
      msg.header.utime = now_utime_;
      msg.header.source = module_;
    }
    bus_.publish(poster_channel(module_, poster), msg);
  }

  // Publishes on a declared output's channel (ModuleSpec::output).
  template <class T>
  void send(const std::string& output, const T& msg) {
    auto it = outputs_.find(output);
    if (it == outputs_.end()) {
      std::fprintf(stderr, "hibre: module '%s' sends on undeclared output '%s'\n", module_.c_str(),
                   output.c_str());
      std::abort();
    }
    bus_.publish(it->second, msg);
  }

  // The latest value of an input, or null before the first one.
  template <class T>
  const T* input(const std::string& name) const {
    auto it = inputs_.find(name);
    if (it == inputs_.end() || !it->second.value) return nullptr;
    return static_cast<const T*>(it->second.value.get());
  }
  const InputSlot* input_slot(const std::string& name) const {
    auto it = inputs_.find(name);
    return it == inputs_.end() ? nullptr : &it->second;
  }

  // The module's own state (set from ModuleSpec::state), shared by its codels.
  template <class S>
  S& state() {
    return *static_cast<S*>(state_.get());
  }

  static std::string poster_channel(const std::string& module, const std::string& poster) {
    return "HIBRE/" + module + "/" + poster;
  }

  // For the runtime.
  void set_time(int64_t utime) { now_utime_ = utime; }
  void set_period(double s) { period_s_ = s; }
  InputSlot& slot(const std::string& name) { return inputs_[name]; }
  void set_state(std::shared_ptr<void> s) { state_ = std::move(s); }
  void set_output_channel(const std::string& output, std::string channel) {
    outputs_[output] = std::move(channel);
  }

 private:
  std::string module_;
  Bus& bus_;
  Parameters& params_;
  int64_t now_utime_ = 0;
  double period_s_ = 0;
  std::map<std::string, int64_t> sequences_;
  std::map<std::string, InputSlot> inputs_;
  std::shared_ptr<void> state_;
  std::map<std::string, std::string> outputs_;
};

}  // namespace hibre::rt
