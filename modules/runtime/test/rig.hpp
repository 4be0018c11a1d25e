#pragma once
// A module and a client in one process on memq://: the client's spin() also
// dispatches the module's messages, and the test steps the task by hand.
#include <gtest/gtest.h>

#include <hibre/module_status_t.hpp>

#include "client.hpp"
#include "example.hpp"
#include "module.hpp"

namespace hibre::rt::testing {

struct Rig {
  Bus bus{"memq://"};
  ModuleSpec spec = example::make_spec();
  Module module{spec, bus, ModuleOptions{}};
  Client client{bus, "test"};
  int64_t utime = 0;

  // Pumps messages until the request has a reply of at least `final` level.
  Reply wait(int64_t id, bool want_final = true) {
    for (int i = 0; i < 200; ++i) {
      client.spin(0);
      auto r = client.latest(id);
      if (r && (!want_final || r->final())) return *r;
    }
    ADD_FAILURE() << "no reply to request " << id;
    return {};
  }
  // Runs the module's task for n periods, pumping messages in between.
  void periods(int n) {
    for (int i = 0; i < n; ++i) {
      utime += static_cast<int64_t>(spec.period_s() * 1e6);
      module.run_period(utime);
      client.spin(0);
    }
  }
  template <class In>
  Reply call(const std::string& service, const In& in) {
    return wait(client.send("example", service, in));
  }
};

}  // namespace hibre::rt::testing
