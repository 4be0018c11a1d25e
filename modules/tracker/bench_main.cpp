// Temporary runner for the render and tracker benchmarks, until `./hibre
// bench` has them: hibre_tmp_bench_render_tracker [--json FILE]
#include <cstdio>
#include <cstring>
#include <exception>

#include "bench_render.hpp"
#include "bench_tracker.hpp"

int main(int argc, char** argv) {
  try {
    hibre::bench::Report report("sim/render and tracker");
    hibre::render::bench_render(report);
    hibre::tracker::bench_tracker(report);
    report.print();
    if (argc == 3 && std::strcmp(argv[1], "--json") == 0) report.write_json(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "benchmark failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
