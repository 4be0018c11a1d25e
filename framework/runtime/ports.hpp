#pragma once
// Typed handles to what a module declares (like Drake's InputPort<T> or
// rclcpp's create_subscription<T>): ModuleSpec::input<T> returns an Input<T>,
// poster<T> a Poster<T>, output<T> an Output<T>, param<T> a Param<T>. A codel
// holds the handle, so a wrong type or an undeclared name does not compile;
// there is no name looked up, and no cast, at run time.
//
// The handles share their port with the spec; the Module that runs the spec
// binds the ports to its bus, its channels and its clock.
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include <hibre/poster_header_t.hpp>

#include "runtime/bus.hpp"
#include "runtime/parameters.hpp"

namespace hibre::rt {

class Context;

template <class T, class = void>
struct has_poster_header : std::false_type {};
template <class T>
struct has_poster_header<T, std::void_t<decltype(std::declval<T&>().header)>>
    : std::is_same<decltype(std::declval<T&>().header), hibre::poster_header_t> {};

// Qualified LCM type name, "hibre.request_t", of an lcm-gen type.
template <class T>
std::string lcm_type_name() {
  return std::string("hibre.") + T::getTypeName();
}

// Aborts with a message: a port used before a Module bound it is a bug.
[[noreturn]] void unbound_port(const std::string& kind, const std::string& name);

// What the Module sees of an input: it hands each message over, and in
// lockstep promotes the pending ones at each tick (Module::promote_inputs).
class InputPortBase {
 public:
  InputPortBase(std::string name, std::string type) : name_(std::move(name)), type_(std::move(type)) {}
  virtual ~InputPortBase() = default;
  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  // Decodes a message; false when it is not a valid message of the type.
  // Visible at once (wall clock, stamped now_utime), or kept pending (lockstep).
  virtual bool receive(const uint8_t* data, size_t size, bool pending, int64_t now_utime) = 0;
  // Makes visible the pending messages stamped before tick_utime, in order.
  virtual void promote(int64_t tick_utime) = 0;
  // Forgets every message (a new Module binds the port).
  virtual void clear() = 0;

 private:
  std::string name_;
  std::string type_;
};

template <class T>
class InputPort final : public InputPortBase {
 public:
  using InputPortBase::InputPortBase;
  bool receive(const uint8_t* data, size_t size, bool pending, int64_t now_utime) override {
    auto msg = std::make_shared<T>();
    if (!hibre::rt::decode(data, size, *msg)) return false;
    if (!pending) {
      set(std::move(msg), now_utime);
      return true;
    }
    // header.utime for a poster with a header; -1 (visible at the next tick)
    // for hardware data from the clock source itself.
    int64_t stamp = -1;
    if constexpr (has_poster_header<T>::value) stamp = msg->header.utime;
    pending_.push_back({std::move(msg), stamp});
    if (pending_.size() > 256) pending_.pop_front();
    return true;
  }
  void promote(int64_t tick_utime) override {
    while (!pending_.empty() && pending_.front().stamp < tick_utime) {
      set(std::move(pending_.front().value), pending_.front().stamp);
      pending_.pop_front();
    }
  }
  void clear() override { *this = InputPort(name(), type()); }

  std::shared_ptr<const T> latest;
  int64_t stamp_utime = 0;  // module-clock time when it was received (lockstep: its stamp)
  int64_t count = 0;        // messages made visible
  int64_t taken = 0;        // count when take_new last returned one
  int64_t skipped = 0;      // messages overwritten before take_new saw them

 private:
  struct Pending {
    std::shared_ptr<const T> value;
    int64_t stamp;
  };
  void set(std::shared_ptr<const T> v, int64_t stamp) {
    latest = std::move(v);
    stamp_utime = stamp;
    ++count;
  }
  std::deque<Pending> pending_;
};

// An input: the latest message of another module's poster or of the hardware.
template <class T>
class Input {
 public:
  explicit Input(std::shared_ptr<InputPort<T>> port) : port_(std::move(port)) {}
  // The latest value, or null before the first one.
  const T* latest() const { return port_->latest.get(); }
  // The latest value if it came since the last take_new, else null. Those
  // that came in between are counted in skipped().
  const T* take_new() const {
    InputPort<T>& p = *port_;
    if (p.count == p.taken) return nullptr;
    p.skipped += p.count - p.taken - 1;
    p.taken = p.count;
    return p.latest.get();
  }
  int64_t count() const { return port_->count; }
  int64_t skipped() const { return port_->skipped; }
  int64_t stamp_utime() const { return port_->stamp_utime; }
  const std::string& name() const { return port_->name(); }
  const std::shared_ptr<InputPort<T>>& port() const { return port_; }

 private:
  std::shared_ptr<InputPort<T>> port_;
};

// Where a poster or an output goes, bound by the Module.
struct SenderPort {
  std::string name;
  std::string type;
  Bus* bus = nullptr;
  const Context* ctx = nullptr;
  std::string channel;
  int64_t sequence = 0;
};

// Fills a poster's header (sequence, stamp, source) from the module's clock.
int64_t context_utime(const Context& ctx);
const std::string& context_module(const Context& ctx);

// A poster: HIBRE/<module>/<name>, latest value with a header.
template <class T>
class Poster {
 public:
  explicit Poster(std::shared_ptr<SenderPort> port) : port_(std::move(port)) {}
  // Publishes msg, filling its header when it has one.
  void publish(T& msg) const {
    SenderPort& p = *port_;
    if (!p.bus) unbound_port("poster", p.name);
    if constexpr (has_poster_header<T>::value) {
      msg.header.sequence = ++p.sequence;
      msg.header.utime = context_utime(*p.ctx);
      msg.header.source = context_module(*p.ctx);
    }
    p.bus->publish(p.channel, msg);
  }
  const std::string& name() const { return port_->name; }
  const std::shared_ptr<SenderPort>& port() const { return port_; }

 private:
  std::shared_ptr<SenderPort> port_;
};

// An output: a fixed (remappable) channel, e.g. HIBRE_HW/motors.
template <class T>
class Output {
 public:
  explicit Output(std::shared_ptr<SenderPort> port) : port_(std::move(port)) {}
  void send(const T& msg) const {
    if (!port_->bus) unbound_port("output", port_->name);
    port_->bus->publish(port_->channel, msg);
  }
  const std::string& name() const { return port_->name; }

 private:
  std::shared_ptr<SenderPort> port_;
};

// The ParamType of a C++ type; others do not compile.
template <class T>
constexpr ParamType param_type_of() {
  if constexpr (std::is_same_v<T, bool>) return ParamType::Boolean;
  else if constexpr (std::is_same_v<T, double>) return ParamType::Number;
  else if constexpr (std::is_same_v<T, int64_t> || std::is_same_v<T, int>) return ParamType::Integer;
  else {
    static_assert(std::is_same_v<T, std::string>, "a parameter is bool, double, int, int64_t or std::string");
    return ParamType::String;
  }
}

// A parameter: its value now (validated when it was set).
template <class T>
class Param {
 public:
  Param(std::shared_ptr<Parameters> params, std::string name)
      : params_(std::move(params)), name_(std::move(name)) {}
  T get() const { return params_->get(name_).template get<T>(); }
  // Sets it (validated); an error message, or nothing.
  std::optional<std::string> set(const T& v) const { return params_->set(name_, v); }
  const std::string& name() const { return name_; }

 private:
  std::shared_ptr<Parameters> params_;
  std::string name_;
};

}  // namespace hibre::rt
