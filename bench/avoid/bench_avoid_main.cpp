// hibre-bench-avoid (`./hibre bench avoid`, in a private network namespace):
//  - the AVOID core's step per 361-beam scan inside BARN trials (thread CPU
//    time; median, p99; Nav2's collision monitor: 4.45 ms per scan);
//  - a laser sweep's publication to the base's motor command that used it,
//    in real time, through hibre-sick, hibre-avoid and hibre-base as
//    processes (p50, p99), beside raw LCM's one hop measured in the same run.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "avoid/bench_latency.hpp"
#include "barn/bench_avoid.hpp"
#include "pipeline/pipeline.hpp"
#include "report/report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hibre-bench-avoid: AVOID's step per scan; sweep to motor command latency in real time"};
  std::string json;
  hibre::bench::LatencyOptions o;
  o.bin_dir = hibre::bench::own_bin_dir();
  app.add_option("--json", json, "write the figures as JSON to this file");
  app.add_option("--scans", o.scans, "sweeps timed through the processes (40 per second)")->capture_default_str();
  app.add_flag("--verbose", o.verbose, "the modules' output on stderr");
  bool group = false;
  app.add_flag("--no-routes", group, "every message on the LCM group, to every process (runtime/bus_routes.hpp)");
  CLI11_PARSE(app, argc, argv);
  o.routes = !group;
  hibre::bench::Report report("avoid");
  try {
    std::fprintf(stderr, "avoid step in BARN trials (worlds 1, 100, 200, 299)...\n");
    hibre::barn::bench_avoid(report);
    std::fprintf(stderr, "sweep to motor command through hibre-sick, hibre-avoid, hibre-base (%d sweeps)...\n",
                 o.scans);
    hibre::bench::bench_scan_to_motor(report, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre-bench-avoid: %s\n", e.what());
    return 1;
  }
  report.print();
  if (!json.empty()) report.write_json(json);
  return 0;
}
