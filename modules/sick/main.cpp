#include "runtime/module_main.hpp"
#include "sick/sick_module.hpp"

int main(int argc, char** argv) {
  auto spec = hibre::sick::make_spec();
  return hibre::rt::module_main(spec, argc, argv);
}
