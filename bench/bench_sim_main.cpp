// hibre-bench-sim: laser scans per second in a dense BARN world (brute force
// as the anchor), camera frames per second (ViSP's vpImageSimulator on the
// same scene as the anchor), and the simulator core's real-time factor.
#include <CLI/CLI.hpp>

#include "sim/bench_laser.hpp"
#include "render/bench_render.hpp"
#include "sim/bench_sim.hpp"
#include "report/report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hibre-bench-sim: laser, camera rendering, simulator real-time factor"};
  std::string json;
  app.add_option("--json", json, "write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  hibre::bench::Report report("sim");
  hibre::world::bench_laser(report);
  hibre::render::bench_render(report);
  hibre::sim::bench_sim(report);
  report.print();
  if (!json.empty()) report.write_json(json);
  return 0;
}
