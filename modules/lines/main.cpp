#include "lines/lines_module.hpp"
#include "runtime/module_main.hpp"

int main(int argc, char** argv) {
  auto spec = hibre::lines::make_spec();
  return hibre::rt::module_main(spec, argc, argv);
}
