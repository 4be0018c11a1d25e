// Temporary runner of bench_servo until bench/ has hibre-bench-servo.
#include <cstring>

#include "servo/bench_servo.hpp"

int main(int argc, char** argv) {
  hibre::bench::Report report("servo");
  hibre::servo::bench_servo(report);
  report.print();
  if (argc == 3 && std::strcmp(argv[1], "--json") == 0) report.write_json(argv[2]);
  return 0;
}
