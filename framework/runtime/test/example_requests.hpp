#pragma once
// The example module's requests, as the runtime's tests send them.
#include <hibre/example_move_t.hpp>

namespace hibre::rt::testing {

inline hibre::example_move_t move(double target, double speed) {
  hibre::example_move_t m{};
  m.target = target;
  m.speed = speed;
  return m;
}

}  // namespace hibre::rt::testing
