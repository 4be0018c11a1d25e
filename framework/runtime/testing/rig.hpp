#pragma once
// hibre::rt::testing::Rig: any module's spec and a client in one process on
// memq://. The client's spin() also dispatches the module's messages; the test
// steps the module's task by hand (run_period at module times it chooses),
// feeds its inputs on their channels and records what it publishes, over the
// same Bus, Module and Client as a real process.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/client.hpp"
#include "runtime/module.hpp"
#include "runtime/spec.hpp"

namespace hibre::rt::testing {

// Messages received on a channel, decoded as T (a message that is not a T
// fails the test).
template <class T>
using Record = std::shared_ptr<std::vector<T>>;

class Rig {
 public:
  explicit Rig(ModuleSpec spec, ModuleOptions options = {});
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  Bus bus{"memq://"};
  ModuleSpec spec;
  Module module;
  Client client{bus, "test"};
  int64_t utime = 0;  // module time of the last period run

  int64_t period_us() const;
  // Runs the task for n periods of the spec's period, pumping messages after each.
  void periods(int n = 1);
  // Runs one period at module time t (>= the last one).
  void period_at(int64_t t);
  // Dispatches what is waiting (replies, inputs, recorded posters).
  void pump() { client.spin(0); }

  // Pumps until the request has a reply (a final one unless want_final is false).
  Reply wait(int64_t id, bool want_final = true);
  template <class In>
  int64_t send(const std::string& service, const In& in) {
    return client.send(module.name(), service, in);
  }
  template <class In>
  Reply call(const std::string& service, const In& in) {
    return wait(send(service, in));
  }
  // SetParameter with a JSON value (e.g. "0.5", "\"name\"").
  Reply set(const std::string& parameter, const std::string& value_json);

  // The channel of an input or output (remapped or its default) and of a poster.
  std::string channel_of(const std::string& input_or_output) const;
  std::string poster_channel(const std::string& poster) const {
    return "HIBRE/" + module.name() + "/" + poster;
  }
  // Publishes msg on an input's channel and dispatches it.
  template <class T>
  void feed(const std::string& input, const T& msg) {
    bus.publish(channel_of(input), msg);
    pump();
  }
  // Records every message on a channel from now on.
  template <class T>
  Record<T> record(const std::string& channel) {
    auto r = std::make_shared<std::vector<T>>();
    bus.subscribe(channel, [r, channel](const Message& m) {
      T msg{};
      if (!decode(m.data, m.size, msg)) {
        ADD_FAILURE() << "a message on " << channel << " is not a " << T::getTypeName();
        return;
      }
      r->push_back(std::move(msg));
    }, 10000);
    return r;
  }
  // Records a poster of the module (HIBRE/<module>/<poster>).
  template <class T>
  Record<T> record_poster(const std::string& poster) {
    return record<T>(poster_channel(poster));
  }
  // The output of a DONE reply, decoded (fails the test otherwise).
  template <class T>
  T output(const Reply& r) {
    T out{};
    EXPECT_EQ(r.status, Reply::Status::Done) << r.exception << ": " << r.message;
    EXPECT_TRUE(decode(r.payload.data(), r.payload.size(), out)) << "not a " << T::getTypeName();
    return out;
  }

 private:
  ModuleOptions options_;
};

}  // namespace hibre::rt::testing
