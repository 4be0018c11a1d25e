// Temporary runner of the laser benchmark, until `./hibre bench sim` runs it.
#include <cstdio>
#include <cstring>
#include <exception>

#include "world/bench_laser.hpp"

int main(int argc, char** argv) {
  try {
    hibre::bench::Report report("sim world: laser raycasting");
    hibre::world::bench_laser(report);
    report.print();
    if (argc == 3 && std::strcmp(argv[1], "--json") == 0) report.write_json(argv[2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre-bench-world-laser: %s\n", e.what());
    return 1;
  }
}
