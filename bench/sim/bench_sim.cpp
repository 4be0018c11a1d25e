#include "sim/bench_sim.hpp"

#include <chrono>
#include <string>

#include "app/simulator.hpp"
#include "world/world_file.hpp"

namespace hibre::sim {

namespace {
// Real-time factor of `seconds` of simulated driving (a slow curve).
double real_time_factor(const std::string& world_file, double seconds, double camera_hz) {
  SimConfig c;
  c.camera_rate_hz = camera_hz;
  c.stop_on_collision = true;
  Simulator s(world::load_world(world_file), c);
  const auto t0 = std::chrono::steady_clock::now();
  const int steps = static_cast<int>(seconds / c.dt);
  for (int i = 0; i < steps; ++i) {
    s.set_command({1.0, 0.8, 0.0});  // every step, as a driver does (the motors time out)
    s.step();
    (void)s.truth();  // the sim computes it every step for the truth channel
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return seconds / wall;
}
}  // namespace

void bench_sim(hibre::bench::Report& report) {
  const std::string dir = HIBRE_WORLDS_DIR;
  std::vector<double> room, room_no_camera, barn;
  for (int i = 0; i < 5; ++i) {
    room.push_back(real_time_factor(dir + "/empty_room.yaml", 10, 10));
    room_no_camera.push_back(real_time_factor(dir + "/empty_room.yaml", 10, 0));
    barn.push_back(real_time_factor(dir + "/barn_0.yaml", 10, 10));
  }
  report.add({"sim core real-time factor, empty room, camera 10 Hz", hibre::bench::median(room), "x",
              {}, "", "median of 5 runs of 10 s"});
  report.add({"sim core real-time factor, empty room, no camera", hibre::bench::median(room_no_camera),
              "x", {}, "", ""});
  report.add({"sim core real-time factor, BARN world 0, camera 10 Hz", hibre::bench::median(barn), "x",
              {}, "", ""});
}

}  // namespace hibre::sim
