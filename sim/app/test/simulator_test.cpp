#include <gtest/gtest.h>

#include <cmath>

#include "app/simulator.hpp"
#include "world/world_file.hpp"

namespace hibre::sim {
namespace {

world::World room() { return world::load_world(std::string(HIBRE_WORLDS_DIR) + "/empty_room.yaml"); }

TEST(Simulator, DrivesStraightAndCountsWheelTurns) {
  SimConfig c;
  c.camera_rate_hz = 0;
  Simulator s(room(), c);
  const double x0 = s.state().x;
  const double r = s.world().robot.geometry.wheel_radius;
  double turned = 0;  // what the wheels really did (they ramp up to 1 rad/s in 0.1 s)
  for (int i = 0; i < 200; ++i) {  // 1 s, a command every step as a driver sends them
    s.set_command({1.0, 1.0, 0.0});
    s.step();
    turned += s.applied().q_ri * c.dt;
  }
  EXPECT_GT(turned, 0.9);
  EXPECT_NEAR(s.state().x - x0, r * turned, 1e-9);
  EXPECT_NEAR(s.encoders().right_wheel_angle, turned, 1e-9);
  EXPECT_NEAR(s.encoders().left_wheel_angle, turned, 1e-9);
  EXPECT_NEAR(s.truth().v, r, 1e-9);
  EXPECT_EQ(s.utime(), 1000000);
}

TEST(Simulator, SensorsComeAtTheirRates) {
  SimConfig c;
  c.dt = 0.005;
  c.laser_rate_hz = 40;
  c.camera_rate_hz = 10;
  Simulator s(room(), c);
  int laser = 0, camera = 0;
  for (int i = 0; i < 200; ++i) {
    auto d = s.step();
    laser += d.laser;
    camera += d.camera;
  }
  EXPECT_EQ(laser, 40);
  EXPECT_EQ(camera, 10);
  EXPECT_EQ(s.frame().width, 640);
  EXPECT_EQ(s.laser_scan().ranges.size(), 361u);
}

TEST(Simulator, ACollisionIsReportedAndFreezesTheRobot) {
  SimConfig c;
  c.camera_rate_hz = 0;
  Simulator s(room(), c);
  int steps = 0;
  while (!s.collided() && steps < 20000) s.set_command({5.0, 5.0, 0.0}), s.step(), ++steps;
  ASSERT_TRUE(s.collided());
  EXPECT_NE(s.truth().collided_with.find("polygon"), std::string::npos);  // a wall
  const double x = s.state().x;
  for (int i = 0; i < 10; ++i) s.step();
  EXPECT_EQ(s.state().x, x);
  EXPECT_EQ(s.truth().min_clearance, 0.0);
}

TEST(Simulator, AStartPoseInCollisionIsRefused) {
  auto w = room();
  w.robot.start.x = 3.99;  // inside the far wall
  EXPECT_THROW(Simulator(w, SimConfig{}), std::invalid_argument);
}

TEST(Simulator, ProjectedTruthFallsOnTheRenderedDotsInOrder) {
  SimConfig c;
  Simulator s(room(), c);
  s.render_frame();
  auto t = s.truth();
  ASSERT_EQ(t.points.size(), 4u);
  for (const auto& p : t.points) {
    ASSERT_TRUE(p.in_view);
    EXPECT_LT(s.frame().at(static_cast<int>(std::lround(p.u)), static_cast<int>(std::lround(p.v))), 60);
  }
  // Top-left, top-right, bottom-right, bottom-left as the camera sees them.
  EXPECT_LT(t.points[0].u, t.points[1].u);
  EXPECT_LT(t.points[1].v, t.points[2].v);
  EXPECT_GT(t.points[2].u, t.points[3].u);
  // Facing the target: it is centred horizontally.
  const double cu = (t.points[0].u + t.points[1].u + t.points[2].u + t.points[3].u) / 4;
  EXPECT_NEAR(cu, c.camera.u0, 1.0);
}

TEST(Simulator, SameSeedSameRun) {
  SimConfig c;
  c.camera_rate_hz = 0;
  c.slip_std = 0.05;
  c.laser.noise_std = 0.02;
  Simulator a(room(), c), b(room(), c);
  a.set_command({2, 1.5, 0.1});
  b.set_command({2, 1.5, 0.1});
  for (int i = 0; i < 100; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ(a.laser_scan().ranges, b.laser_scan().ranges);
}

TEST(Simulator, ANonFiniteCommandIsRefusedAndTheLastOneKept) {
  SimConfig c;
  c.camera_rate_hz = 0;
  Simulator s(room(), c);
  EXPECT_TRUE(s.set_command({1.0, 1.0, 0.0}));
  EXPECT_FALSE(s.set_command({std::nan(""), 1.0, 0.0}));
  EXPECT_FALSE(s.set_command({1.0, 1.0, INFINITY}));
  EXPECT_EQ(s.command().q_ri, 1.0);
  EXPECT_NO_THROW(s.step());
}

TEST(Simulator, BadConfigIsRefusedWithTheFieldName) {
  SimConfig c;
  c.dt = -1;
  try {
    Simulator s(room(), c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dt"), std::string::npos);
  }
}

}  // namespace
}  // namespace hibre::sim
