#include "barn/bench_avoid.hpp"

#include "barn/trial.hpp"
#include "robot/geometry_yaml.hpp"

namespace hibre::barn {

void bench_avoid(hibre::bench::Report& report) {
  const std::string dir = HIBRE_BARN_DATA_DIR;
  const Protocol protocol = load_protocol(dir + "/barn_meta.json");
  const auto grids = world::load_barn_grids(dir + "/barn_grids_300.txt");
  const robot::Geometry jackal = robot::load_preset("jackal");
  std::vector<double> us;
  // Worlds from sparse to dense, one trial each.
  for (int w : {1, 100, 200, 299}) {
    const TrialResult r = run_trial(grids.at(static_cast<size_t>(w)), protocol.path_length.at(static_cast<size_t>(w)),
                                    jackal, protocol, TrialConfig{}, 1, true);
    us.insert(us.end(), r.avoid_us.begin(), r.avoid_us.end());
  }
  report.add({"avoid step per 361-beam scan, median", hibre::bench::median(us), "us", {}, "",
              "< 50 (Nav2 collision monitor: 4450)"});
  report.add({"avoid step per 361-beam scan, p99", hibre::bench::quantile(us, 0.99), "us", {}, "", "< 50"});
  report.add({"avoid steps measured", static_cast<double>(us.size()), "steps", {}, "", ""});
}

}  // namespace hibre::barn
