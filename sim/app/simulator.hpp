#pragma once
// Simulator: the robot's hardware and its world, as a pure core (no LCM, no
// clock). It holds the true state, integrates it over each step from what the
// motors do with their command (motors.hpp: the robot's physical limits and
// the motors' own timeout), detects collisions, and produces what the
// hardware would: encoder readings every step, laser sweeps and camera frames
// at their rates, and the ground truth (for evaluation only).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/motors.hpp"
#include "render/image8.hpp"
#include "render/render.hpp"
#include "render/scene.hpp"
#include "world/integrate.hpp"
#include "world/laser.hpp"
#include "world/obstacle_map.hpp"
#include "world/world.hpp"

namespace hibre::sim {

struct SimConfig {
  double dt = 0.005;              // s per step (one lockstep tick)
  double laser_rate_hz = 40;      // the SICK's sweeps (25 ms cycle in the paper)
  double camera_rate_hz = 10;     // frames; 0 = no camera
  world::LaserConfig laser;       // beams, range, noise, mounting, seed
  render::Intrinsics camera;      // pinhole intrinsics of the camera
  render::RenderOptions render;   // blur, noise (its seed advances per frame)
  double slip_std = 0;            // wheel slip: ground speed factor ~ N(1, slip_std)
  uint32_t seed = 1;              // slip and laser noise
  bool stop_on_collision = true;  // a collision freezes the robot (the run has failed)
  double motor_timeout_s = 0.5;   // no command for this long: the motors stop (motors.hpp)
  double motor_accel_window_s = 0.01;  // the motors' acceleration budget (motors.hpp)
};
// Throws std::invalid_argument naming the bad field.
void validate(const SimConfig& c);

struct ProjectedPoint {
  double u = 0, v = 0;   // pixels
  bool in_view = false;  // in front of the camera and inside the image (occlusion not checked)
};

struct GroundTruth {
  int64_t utime = 0;
  world::State state;
  double v = 0, w = 0;          // true base twist over the last step
  double min_clearance = 0;     // footprint to nearest obstacle (m)
  bool collision = false;       // touching now (or frozen after a collision)
  std::string collided_with;    // e.g. "circle 12", "polygon 3"
  std::vector<ProjectedPoint> points;  // the first target's dots in the image
};

struct Encoders {
  int64_t utime = 0;
  double right_wheel_angle = 0, left_wheel_angle = 0, pan_angle = 0;
  double right_wheel_speed = 0, left_wheel_speed = 0, pan_rate = 0;
};

class Simulator {
 public:
  Simulator(world::World world, SimConfig config);

  // The command the motors get now. They follow it within the robot's limits
  // while it is fresh (a driver sends one every period); without a new one for
  // config.motor_timeout_s they stop. A command that is not finite is refused
  // (false): the motors keep the last, and its age.
  bool set_command(const robot::WheelCommand& q);
  const robot::WheelCommand& command() const { return motors_.commanded(); }
  // What the wheels and the pan really did over the last step.
  const robot::WheelCommand& applied() const { return applied_; }

  // Advances by dt. Returns which sensors produced a new reading in this step.
  struct Due {
    bool laser = false;
    bool camera = false;
  };
  Due step();

  int64_t utime() const { return utime_; }
  int64_t steps() const { return steps_; }
  const world::World& world() const { return world_; }
  const SimConfig& config() const { return config_; }
  const world::State& state() const { return state_; }
  const world::LaserScan& laser_scan() const { return scan_; }  // the latest sweep
  const render::Image8& frame() const { return frame_; }        // the latest frame
  Encoders encoders() const;
  GroundTruth truth() const;
  bool collided() const { return collided_; }

  // Renders now (e.g. for a first frame, or tests) without waiting for the rate.
  void render_frame();
  void sweep_laser();

 private:
  world::World world_;
  SimConfig config_;
  world::ObstacleMap map_;
  render::Scene scene_;
  world::Laser laser_;
  render::Renderer renderer_;
  world::SlipModel slip_;
  world::State state_;
  world::State previous_;
  Motors motors_;
  robot::WheelCommand applied_;  // what the wheels really did over the last step
  world::LaserScan scan_;
  render::Image8 frame_;
  int64_t utime_ = 0;
  int64_t steps_ = 0;
  int64_t next_laser_us_ = 0;
  int64_t next_camera_us_ = 0;
  int64_t frames_ = 0;
  bool collided_ = false;
  std::string collided_with_;
};

}  // namespace hibre::sim
