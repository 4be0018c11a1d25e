// hibre-bench-camera (`./hibre bench camera`, in a private network
// namespace): a camera frame's publication to the base's motor command that
// used it, in real time, through hibre-tracker, hibre-servo and hibre-base as
// processes (p50, p99, and each hop), beside raw LCM's one hop measured in
// the same run (issue 13: the pipeline latencies).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "camera/frame_latency.hpp"
#include "pipeline/pipeline.hpp"
#include "report/report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hibre-bench-camera: camera frame to motor command latency in real time (tracker, servo, base)"};
  std::string json;
  hibre::bench::FrameLatencyOptions o;
  o.bin_dir = hibre::bench::own_bin_dir();
  app.add_option("--json", json, "write the figures as JSON to this file");
  app.add_option("--frames", o.frames, "frames timed through the processes (10 per second)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  bool quick = false;
  app.add_flag("--quick", quick, "a short run: 40 frames");
  app.add_flag("--verbose", o.verbose, "the modules' output on stderr");
  CLI11_PARSE(app, argc, argv);
  if (quick) o.frames = 40;
  hibre::bench::Report report("camera");
  try {
    std::fprintf(stderr, "frame to motor command through hibre-tracker, hibre-servo, hibre-base (%d frames, %.0f s)...\n",
                 o.frames, o.frames / 10.0 + 2);
    hibre::bench::bench_frame_to_motor(report, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre-bench-camera: %s\n", e.what());
    return 1;
  }
  report.print();
  if (!json.empty()) report.write_json(json);
  return 0;
}
