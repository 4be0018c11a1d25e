#include "runtime/module_main.hpp"
#include "servo/servo_module.hpp"

int main(int argc, char** argv) {
  auto spec = hibre::servo::make_spec();
  return hibre::rt::module_main(spec, argc, argv);
}
