#pragma once
// The example module: a point moving on a line. It uses every feature of the
// runtime (a validated parameter, functions, interruptible activities, a
// poster, an input, an exception) and serves the runtime's tests, benchmark
// and the temporary demo.
#include <hibre/example_state_t.hpp>

#include "runtime/spec.hpp"

namespace hibre::example {

// The pure core: one period of motion toward the target.
struct Point {
  double position = 0;
  double velocity = 0;
};
// Moves at most speed*dt toward target; returns true when it is reached.
bool step_toward(Point& p, double target, double speed, double dt);

// The module's declaration.
rt::ModuleSpec make_spec();

}  // namespace hibre::example
