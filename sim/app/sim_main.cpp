// hibre-sim: the simulator process (see sim_module.hpp).
#include "app/sim_module.hpp"

int main(int argc, char** argv) {
  auto spec = hibre::sim::make_sim_spec();
  return hibre::sim::sim_main(spec, argc, argv);
}
