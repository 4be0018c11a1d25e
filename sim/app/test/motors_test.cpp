// The motors' physical limits and timeout (motors.hpp), on their own and in
// the simulator: whatever the command, the wheels stay within the robot's
// speed and acceleration limits and the pan within its rate limit; a driver
// that respects the limits at its own period passes unchanged.
#include <gtest/gtest.h>

#include <cmath>

#include "app/motors.hpp"
#include "robot/geometry_yaml.hpp"
#include "app/simulator.hpp"
#include "world/world_file.hpp"

namespace hibre::sim {
namespace {

constexpr double kDt = 0.005;
constexpr int64_t kDtUs = 5000;

MotorLimits hibre2bis() { return motor_limits(robot::load_preset("hibre2bis"), 0.01, 0.5); }

TEST(Motors, SaturateTheWheelSpeedsAndThePanRate) {
  const MotorLimits l = hibre2bis();
  ASSERT_EQ(l.wheel_speed_max, 6.0);
  ASSERT_EQ(l.pan_rate_max, 1.2);
  Motors m(l);
  for (double q : {50.0, 1e300, -1e300}) {
    int64_t t = 0;
    double last_ri = m.applied().q_ri;
    for (int i = 0; i < 400; ++i, t += kDtUs) {  // 2 s: long enough to reach any speed
      m.command({q, -q, q}, t);
      const auto a = m.step(t, kDt);
      EXPECT_LE(std::abs(a.q_ri), 6.0);
      EXPECT_LE(std::abs(a.q_le), 6.0);
      EXPECT_LE(std::abs(a.q_pl), 1.2);
      EXPECT_LE(std::abs(a.q_ri - last_ri), 10.0 * 0.01 + 1e-12);  // at most the window's budget
      last_ri = a.q_ri;
    }
    EXPECT_EQ(m.applied().q_ri, std::copysign(6.0, q));
    EXPECT_EQ(m.applied().q_le, -std::copysign(6.0, q));
    EXPECT_EQ(m.applied().q_pl, std::copysign(1.2, q));
  }
}

TEST(Motors, AWildCommandRampsAtTheAccelerationLimit) {
  Motors m(hibre2bis());
  int64_t t = 0;
  std::vector<double> speeds;
  for (int i = 0; i < 120; ++i, t += kDtUs) {  // 0.6 s
    m.command({1e300, 1e300, 0}, t);
    speeds.push_back(m.step(t, kDt).q_ri);
  }
  // A first step of the window's budget, then 10 rad/s^2: 6 rad/s after 0.59 s.
  EXPECT_NEAR(speeds[0], 0.1, 1e-12);
  for (size_t i = 1; i < speeds.size(); ++i) EXPECT_LE(speeds[i] - speeds[i - 1], 10.0 * kDt + 1e-12);
  EXPECT_NEAR(speeds[59], 0.1 + 59 * 0.05, 1e-9);  // 0.3 s in: 3.05 rad/s, not 6 (nor 1e300)
  // Over any stretch L, the change is at most a * (L + window).
  for (size_t i = 0; i + 20 < speeds.size(); ++i)
    EXPECT_LE(speeds[i + 20] - speeds[i], 10.0 * (20 * kDt + 0.01) + 1e-9);
  EXPECT_EQ(speeds.back(), 6.0);
}

// The base driver's commands: every 10 ms a step of at most wheel_accel_max *
// 10 ms (as base::Limiter sends them, within 1e-9 of the step), from rest to
// full speed and back to a stop. The simulator's 5 ms steps must not alter them.
TEST(Motors, ADriverWithinTheLimitsAtItsPeriodPassesUnchanged) {
  Motors m(hibre2bis());
  int64_t t = 0;
  double wanted = 0;
  auto drive = [&](double step_per_period, int periods) {
    for (int p = 0; p < periods; ++p) {
      wanted = std::clamp(wanted + step_per_period, 0.0, 6.0);
      const robot::WheelCommand q{wanted, wanted * 0.5, 0.3};
      m.command(q, t);
      for (int k = 0; k < 2; ++k, t += kDtUs) {
        const auto a = m.step(t, kDt);
        ASSERT_EQ(a.q_ri, q.q_ri) << "at t=" << t;
        ASSERT_EQ(a.q_le, q.q_le);
        ASSERT_EQ(a.q_pl, q.q_pl);
      }
    }
  };
  drive(0.1 * (1 + 1e-9), 70);   // up to 6 rad/s, then held
  drive(-0.1 * (1 + 1e-9), 70);  // down to 0
  EXPECT_EQ(m.applied().q_ri, 0.0);
}

TEST(Motors, StopAfterTheTimeoutAtTheAccelerationLimit) {
  Motors m(hibre2bis());
  int64_t t = 0;
  for (int i = 0; i < 200; ++i, t += kDtUs) {
    m.command({6, 6, 1}, t);
    m.step(t, kDt);
  }
  ASSERT_EQ(m.applied().q_ri, 6.0);
  // Silence: the command holds for 0.5 s, then the motors ramp down to rest.
  const int64_t last = t - kDtUs;
  for (; t - last <= 500000; t += kDtUs) EXPECT_EQ(m.step(t, kDt).q_ri, 6.0) << t - last;
  EXPECT_EQ(m.step(t, kDt).q_pl, 0.0);
  EXPECT_LT(m.applied().q_ri, 6.0);
  EXPECT_GT(m.applied().q_ri, 5.8);
  for (int i = 0; i < 200; ++i, t += kDtUs) m.step(t, kDt);
  EXPECT_EQ(m.applied().q_ri, 0.0);
  EXPECT_EQ(m.applied().q_le, 0.0);
}

TEST(Motors, NeverACommandMeansRestAndANonFiniteOneIsRefused) {
  Motors m(hibre2bis());
  EXPECT_EQ(m.step(0, kDt).q_ri, 0.0);
  EXPECT_TRUE(m.command({0.05, 0.05, 0}, 0));
  EXPECT_FALSE(m.command({NAN, 1, 0}, 5000));
  EXPECT_FALSE(m.command({1, INFINITY, 0}, 5000));
  EXPECT_EQ(m.commanded().q_ri, 0.05);
  EXPECT_EQ(m.step(5000, kDt).q_ri, 0.05);
}

TEST(Motors, LimitsMustBeFiniteAndPositive) {
  MotorLimits l = hibre2bis();
  l.timeout_s = 0;
  EXPECT_THROW(Motors{l}, std::invalid_argument);
  l = hibre2bis();
  l.wheel_accel_max = NAN;
  EXPECT_THROW(Motors{l}, std::invalid_argument);
}

// In the simulator: 50 rad/s and 1e300 on every wheel and the pan, sent every
// step; the true motion stays within the robot's limits (r = 0.1 m, DY = 0.25 m:
// 0.6 m/s, 2.4 rad/s, 1 m/s^2; the pan 1.2 rad/s).
TEST(SimulatorMotors, TheTruthStaysWithinTheRobotsLimits) {
  const world::World w = world::load_world(std::string(HIBRE_WORLDS_DIR) + "/empty_room.yaml");
  for (double q : {50.0, 1e300}) {
    SimConfig c;
    c.camera_rate_hz = 0;
    c.stop_on_collision = false;
    Simulator s(w, c);
    std::vector<GroundTruth> truth;
    for (int i = 0; i < 120; ++i) {  // 0.6 s, spinning on the spot
      s.set_command({q, -q, q});
      s.step();
      truth.push_back(s.truth());
      EXPECT_LE(std::abs(s.truth().w), 2.4 + 1e-9);
      EXPECT_LE(std::abs(s.truth().v), 0.6 + 1e-9);
      EXPECT_LE(std::abs(s.encoders().pan_rate), 1.2 + 1e-9);
    }
    // 0.3 s in: at 10 rad/s^2 the wheels reach 3 rad/s, the base 1.2 rad/s,
    // having turned about 0.18 rad (not 1.2 rad).
    const double turned = world::wrap_angle(truth[59].state.theta - w.robot.start.theta);
    EXPECT_GT(turned, 0.15);
    EXPECT_LT(turned, 0.2);
    EXPECT_NEAR(truth[59].state.pan - w.robot.start_pan, 1.2 * 0.3, 1e-9);
  }
}

TEST(SimulatorMotors, TheMotorsStopWithoutCommands) {
  SimConfig c;
  c.camera_rate_hz = 0;
  Simulator s(world::load_world(std::string(HIBRE_WORLDS_DIR) + "/empty_room.yaml"), c);
  s.set_command({1.0, 1.0, 0.0});
  s.step();
  const double x0 = s.state().x;
  for (int i = 0; i < 100; ++i) s.step();  // 0.5 s: still the command
  EXPECT_EQ(s.applied().q_ri, 1.0);
  for (int i = 0; i < 30; ++i) s.step();   // ramps down at 10 rad/s^2 within 0.1 s
  EXPECT_EQ(s.applied().q_ri, 0.0);
  const double x1 = s.state().x;
  for (int i = 0; i < 100; ++i) s.step();
  EXPECT_EQ(s.state().x, x1);
  EXPECT_GT(x1 - x0, 0.04);  // about 0.1 m/s for 0.5 s
}

}  // namespace
}  // namespace hibre::sim
