// hibre-bench-servo: the servo law against vpServo::computeControlLaw on the
// same 4-point task, the tracker against vpDot2 on the same frames, and
// full-frame detection.
#include <CLI/CLI.hpp>

#include "servo/bench_servo.hpp"
#include "tracker/bench_tracker.hpp"
#include "report/report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hibre-bench-servo: servo law vs vpServo, tracker vs vpDot2"};
  std::string json;
  app.add_option("--json", json, "write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  hibre::bench::Report report("servo");
  hibre::servo::bench_servo(report);
  hibre::tracker::bench_tracker(report);
  report.print();
  if (!json.empty()) report.write_json(json);
  return 0;
}
