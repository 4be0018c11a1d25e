// hibre clock: a lockstep clock source without a simulator, to run modules
// started with --clock sim (tests, benchmarks, debugging a module alone).
#include <cstdio>
#include <sstream>

#include "cli/cli_common.hpp"
#include "runtime/lockstep.hpp"

namespace hibre::cli {

namespace {

struct Args {
  std::string modules, url;
  double dt = 0.01;
  long ticks = 100;
  double ack_timeout = 2.0, startup_timeout = 15.0;
  bool quiet = false;
};

int run(const Args& a) {
  std::vector<std::string> names;
  std::stringstream ss(a.modules);
  for (std::string n; std::getline(ss, n, ',');)
    if (!n.empty()) names.push_back(n);
  if (names.empty() || !(a.dt > 0) || a.ticks <= 0) {
    std::fprintf(stderr, "hibre clock: need --modules A,B,..., --dt > 0 and --ticks > 0\n");
    return kUsage;
  }
  rt::Bus bus(a.url);
  rt::LockstepOptions o;
  o.dt_us = static_cast<int64_t>(a.dt * 1e6 + 0.5);
  o.ack_timeout_s = a.ack_timeout;
  o.startup_timeout_s = a.startup_timeout;
  rt::LockstepClock clock(bus, names, o);
  // The first tick waits for every module to be up: time the rest only.
  for (const auto& d : clock.step())
    std::fprintf(stderr, "hibre clock: module '%s' never acknowledged (dead)\n", d.c_str());
  const int64_t start = rt::wall_utime();
  int failures = 0;
  for (long i = 1; i < a.ticks; ++i) {
    for (const auto& d : clock.step()) {
      std::fprintf(stderr, "hibre clock: module '%s' stopped acknowledging at tick %ld (dead)\n",
                   d.c_str(), static_cast<long>(clock.tick()));
      ++failures;
    }
  }
  const double wall = static_cast<double>(rt::wall_utime() - start) * 1e-6;
  if (!a.quiet)
    std::printf("%ld ticks, %.3f s simulated, %.3f s wall, %.0f ticks/s, real-time factor %.1f\n",
                static_cast<long>(clock.tick()), static_cast<double>(clock.now_utime()) * 1e-6,
                wall, static_cast<double>(a.ticks - 1) / wall,
                static_cast<double>(clock.now_utime()) * 1e-6 / wall);
  return clock.live().size() == names.size() && failures == 0 ? kOk : kFailed;
}

}  // namespace

void add_clock(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("clock", "lockstep clock source for modules run with --clock sim");
  auto a = std::make_shared<Args>();
  sub->add_option("--modules", a->modules, "the modules to wait for, comma-separated")->required();
  sub->add_option("--dt", a->dt, "simulated seconds per tick")->capture_default_str();
  sub->add_option("--ticks", a->ticks, "how many ticks")->capture_default_str();
  sub->add_option("--ack-timeout", a->ack_timeout, "a module silent this long is dead (s)")->capture_default_str();
  sub->add_option("--startup-timeout", a->startup_timeout, "for a module's first ack (s)")->capture_default_str();
  sub->add_flag("-q,--quiet", a->quiet, "no summary line");
  sub->add_option("--lcm-url", a->url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  sub->callback([&result, a] { result = run(*a); });
}

}  // namespace hibre::cli
