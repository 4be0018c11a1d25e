#include "runtime/module_main.hpp"
#include "tracker/tracker_module.hpp"

int main(int argc, char** argv) {
  auto spec = hibre::tracker::make_spec();
  return hibre::rt::module_main(spec, argc, argv);
}
