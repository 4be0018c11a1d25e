#include "sim/bench_laser.hpp"

#include <time.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "world/barn.hpp"
#include "world/collision.hpp"
#include "world/laser.hpp"
#include "world/world.hpp"

#ifndef HIBRE_WORLDS_DIR
#error "HIBRE_WORLDS_DIR must be defined by the build"
#endif

namespace hibre::world {

namespace {

// CPU time of this thread: the figure is per core, and other processes on a
// shared machine do not inflate it.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct DenseBarn {
  BarnGrid grid;
  ObstacleMap map;
};

DenseBarn densest_barn_world() {
  const auto grids = load_barn_grids(std::string(HIBRE_WORLDS_DIR) + "/barn/barn_grids_300.txt");
  const BarnGrid* densest = &grids.at(0);
  for (const auto& g : grids) {
    if (g.count() > densest->count()) densest = &g;
  }
  std::vector<Circle> circles;
  for (const auto& c : barn_cylinder_centres(*densest)) circles.push_back({c, kBarnRadius});
  for (const auto& c : barn_containment_centres()) circles.push_back({c, kBarnRadius});
  return {*densest, ObstacleMap(std::move(circles), {})};
}

// Poses where a 0.2 m robot fits: inside the grid and the containment corridor.
std::vector<robot::BasePose> free_poses(const ObstacleMap& map, int n) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> x(-4.3, -0.2), y(0.3, 9.5), theta(-M_PI, M_PI);
  robot::Footprint f;
  f.radius = 0.2;
  std::vector<robot::BasePose> poses;
  for (int tries = 0; static_cast<int>(poses.size()) < n && tries < 100 * n; ++tries) {
    const robot::BasePose p{x(rng), y(rng), theta(rng)};
    if (!collides(map, f, p)) poses.push_back(p);
  }
  if (poses.empty()) throw std::runtime_error("bench_laser: no free pose in the BARN world");
  return poses;
}

// Scans per second of `scan_once(pose)` over the poses, for about `seconds`.
template <class F>
double scans_per_second(const std::vector<robot::BasePose>& poses, double seconds, F scan_once) {
  long scans = 0;
  const double start = thread_seconds();
  double elapsed = 0;
  do {
    for (int k = 0; k < 64; ++k) scan_once(poses[scans++ % poses.size()]);
    elapsed = thread_seconds() - start;
  } while (elapsed < seconds);
  return static_cast<double>(scans) / elapsed;
}

}  // namespace

void bench_laser(hibre::bench::Report& report) {
  const DenseBarn barn = densest_barn_world();
  const std::vector<robot::BasePose> poses = free_poses(barn.map, 2000);
  LaserConfig exact;
  exact.noise_std = 0;
  Laser laser(exact);
  LaserConfig noisy_config;
  noisy_config.noise_std = 0.01;
  Laser noisy(noisy_config);
  LaserScan scan;

  // The same beams one by one: by brute force (every shape for every beam),
  // and by a walk through the grid's cells.
  std::vector<Vec2> dirs;
  auto per_beam_scan = [&](const robot::BasePose& p, bool brute) {
    laser.directions(p, dirs);
    scan.ranges.resize(exact.beams);
    const Vec2 o = laser.origin(p);
    for (int i = 0; i < exact.beams; ++i) {
      const double t = brute ? barn.map.raycast_brute_force(o, dirs[i], exact.max_range)
                             : barn.map.raycast(o, dirs[i], exact.max_range);
      scan.ranges[i] = t == kNoHit ? exact.max_range : t;
    }
  };
  auto brute_scan = [&](const robot::BasePose& p) { per_beam_scan(p, true); };
  auto walk_scan = [&](const robot::BasePose& p) { per_beam_scan(p, false); };

  // The scan must give brute force's answer, else the figure means nothing.
  for (int k = 0; k < 50; ++k) {
    laser.scan_exact(barn.map, poses[k], scan);
    const std::vector<double> fast = scan.ranges;
    brute_scan(poses[k]);
    for (int i = 0; i < exact.beams; ++i) {
      if (fast[i] != scan.ranges[i]) throw std::logic_error("bench_laser: the scan differs from brute force");
    }
  }

  std::vector<double> grid_runs, noisy_runs, walk_runs, brute_runs;
  for (int run = 0; run < 5; ++run) {
    grid_runs.push_back(scans_per_second(poses, 0.3, [&](const robot::BasePose& p) { laser.scan_exact(barn.map, p, scan); }));
    noisy_runs.push_back(scans_per_second(poses, 0.15, [&](const robot::BasePose& p) { noisy.scan(barn.map, p, scan); }));
    walk_runs.push_back(scans_per_second(poses, 0.1, walk_scan));
    brute_runs.push_back(scans_per_second(poses, 0.1, brute_scan));
  }
  const std::string world = "BARN world " + std::to_string(barn.grid.index) + ", " +
                            std::to_string(barn.map.circles().size()) + " cylinders";
  const double brute = hibre::bench::median(brute_runs);
  report.add({"laser scans/s, 361 beams (" + world + ")", hibre::bench::median(grid_runs), "scans/s", brute,
              "brute-force raycast", ">= 100000"});
  report.add({"laser scans/s with 0.01 m noise", hibre::bench::median(noisy_runs), "scans/s", brute,
              "brute-force raycast", ""});
  report.add({"laser scans/s, one grid walk per beam", hibre::bench::median(walk_runs), "scans/s", brute,
              "brute-force raycast", ""});
  report.add({"laser ns per beam", 1e9 / (hibre::bench::median(grid_runs) * exact.beams), "ns", std::nullopt, "", ""});
}

}  // namespace hibre::world
