// hibre-bench-lines: the wall/floor boundary tracker's cost per frame
// (modules/lines), with ViSP's vpMeLine as the anchor.
#include <CLI/CLI.hpp>

#include "lines/bench_lines.hpp"
#include "report/report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hibre-bench-lines: the line tracker's cost per frame"};
  std::string json;
  app.add_option("--json", json, "write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  hibre::bench::Report report("lines");
  hibre::lines::bench_lines(report);
  report.print();
  if (!json.empty()) report.write_json(json);
  return 0;
}
