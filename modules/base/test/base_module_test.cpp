// The base module through the runtime on memq://: limits, watchdog,
// Enable/Disable/Stop, SetVelocity, SetLimits, parameters and the odometry
// poster, with a stand-in hardware loop (base_rig.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include <hibre/abort_t.hpp>
#include <hibre/base_limits_t.hpp>
#include <hibre/base_velocity_t.hpp>
#include <hibre/empty_t.hpp>
#include <hibre/set_parameter_t.hpp>
#include <hibre/text_t.hpp>

#include "base_rig.hpp"

namespace hibre::base::testing {
namespace {

using S = rt::Reply::Status;
using Empty = hibre::empty_t;

hibre::base_velocity_t velocity(double v, double w, double pan_rate, double duration_s) {
  hibre::base_velocity_t b{};
  b.v = v;
  b.w = w;
  b.pan_rate = pan_rate;
  b.duration_s = duration_s;
  return b;
}

TEST(BaseModule, PublishesMotorsAndOdometryEveryPeriod) {
  BaseRig rig;
  rig.periods(5);
  ASSERT_EQ(rig.motors.size(), 5u);
  ASSERT_EQ(rig.odometry.size(), 5u);
  EXPECT_EQ(rig.last_motors().utime, 50000);
  EXPECT_EQ(rig.last_odometry().header.source, "base");
  EXPECT_EQ(rig.last_odometry().header.sequence, 5);
  EXPECT_EQ(rig.last_odometry().command_source, "none");
  EXPECT_TRUE(rig.last_odometry().enabled);
  EXPECT_FALSE(rig.last_odometry().watchdog_tripped);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
}

TEST(BaseModule, WatchdogStopsAfter100msOfSilenceAndANewCommandResumes) {
  BaseRig rig;
  rig.periods_commanding(30, 2, 2);  // 2 rad/s is reached in 20 periods at 10 rad/s^2
  ASSERT_EQ(rig.last_motors().q_ri, 2);
  ASSERT_EQ(rig.last_odometry().command_source, "input");
  // Silence. The last command was seen by the last period: it drives for 9 more
  // periods (ages 10..90 ms); at 100 ms the watchdog trips and the stop is ramped.
  rig.periods(9);
  EXPECT_EQ(rig.last_motors().q_ri, 2);
  EXPECT_FALSE(rig.last_odometry().watchdog_tripped);
  rig.periods(1);
  EXPECT_NEAR(rig.last_motors().q_ri, 1.9, 1e-12);
  EXPECT_TRUE(rig.last_odometry().watchdog_tripped);
  EXPECT_EQ(rig.last_odometry().command_source, "none");
  rig.periods(19);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
  EXPECT_EQ(rig.last_motors().q_le, 0);
  rig.periods(50);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
  // A new command: it drives again, ramped from rest.
  rig.periods_commanding(1, 2, 2);
  EXPECT_NEAR(rig.last_motors().q_ri, 0.1, 1e-12);
  EXPECT_FALSE(rig.last_odometry().watchdog_tripped);
  EXPECT_EQ(rig.last_odometry().command_source, "input");
}

TEST(BaseModule, WatchdogDurationIsAParameter) {
  BaseRig rig;
  ASSERT_EQ(rig.set("watchdog_s", "0.05").status, S::Done);
  rig.periods_commanding(30, 1, 1);
  rig.periods(4);
  EXPECT_FALSE(rig.last_odometry().watchdog_tripped);
  rig.periods(1);
  EXPECT_TRUE(rig.last_odometry().watchdog_tripped);
  EXPECT_EQ(rig.set("watchdog_s", "0.001").exception, rt::exc::kInvalidArgument);  // below a period
}

TEST(BaseModule, SpeedAndAccelerationLimitsKeepThePathCurvature) {
  BaseRig rig;
  // Twice the speed limit on a curve: scaled to (6, 3), reached at 10 rad/s^2.
  double prev_ri = 0, prev_le = 0;
  for (int i = 0; i < 100; ++i) {
    rig.periods_commanding(1, 12, 6);
    const auto& m = rig.last_motors();
    ASSERT_LE(std::abs(m.q_ri - prev_ri), 0.1 + 1e-9) << "period " << i;
    ASSERT_LE(std::abs(m.q_le - prev_le), 0.1 + 1e-9) << "period " << i;
    ASSERT_NEAR(m.q_ri, 2 * m.q_le, 1e-9) << "curvature changed at period " << i;
    ASSERT_LE(std::max(std::abs(m.q_ri), std::abs(m.q_le)), 6.0);
    prev_ri = m.q_ri;
    prev_le = m.q_le;
  }
  EXPECT_DOUBLE_EQ(rig.last_motors().q_ri, 6);
  EXPECT_DOUBLE_EQ(rig.last_motors().q_le, 3);
  // The robot followed the arc of the command: its pose lies on the circle of
  // curvature (q_ri - q_le) / (DY (q_ri + q_le)) through the origin.
  const double kappa = (12.0 - 6.0) / (rig.geometry.half_axle * (12.0 + 6.0));
  const double R = 1 / kappa;
  EXPECT_NEAR(std::hypot(rig.truth.x, rig.truth.y - R), R, 1e-9);
}

TEST(BaseModule, PanRateIsLimitedAndThePanStopsAtItsLimit) {
  BaseRig rig;
  rig.periods(1);  // the encoders (pan angle) are in
  rig.periods_commanding(1, 0, 0, 5.0);
  EXPECT_DOUBLE_EQ(rig.last_motors().q_pan, 1.2);
  // 2.6 rad at 1.2 rad/s: 2.17 s; command it for 3 s.
  for (int i = 0; i < 300; ++i) {
    rig.periods_commanding(1, 0, 0, 5.0);
    ASSERT_LE(rig.pan, rig.geometry.pan_max + 1e-12);
  }
  EXPECT_NEAR(rig.pan, rig.geometry.pan_max, 1e-9);
  EXPECT_EQ(rig.last_motors().q_pan, 0);
  EXPECT_NEAR(rig.last_odometry().pan, rig.geometry.pan_max, 1e-9);
  // Back is allowed.
  rig.periods_commanding(1, 0, 0, -0.5);
  EXPECT_DOUBLE_EQ(rig.last_motors().q_pan, -0.5);
}

TEST(BaseModule, DisabledMeansZeroAlwaysUntilEnable) {
  BaseRig rig;
  rig.periods_commanding(30, 3, 3);
  ASSERT_EQ(rig.call("Disable", Empty{}).status, S::Done);
  rig.periods_commanding(1, 3, 3);
  EXPECT_EQ(rig.last_motors().q_ri, 0);  // immediate, no ramp
  EXPECT_FALSE(rig.last_odometry().enabled);
  rig.periods_commanding(20, 3, 3);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
  rt::Reply r = rig.call("SetVelocity", velocity(0.1, 0, 0, 1));
  EXPECT_EQ(r.status, S::Error);
  EXPECT_EQ(r.exception, kDisabled);
  ASSERT_EQ(rig.call("Enable", Empty{}).status, S::Done);
  rig.periods_commanding(1, 3, 3);
  EXPECT_NEAR(rig.last_motors().q_ri, 0.1, 1e-12);  // ramped up from rest
  EXPECT_TRUE(rig.last_odometry().enabled);
}

TEST(BaseModule, SetVelocityRunsForItsDurationAndEndsStopped) {
  BaseRig rig;
  // 0.25 m/s straight for 1 s: 2.5 rad/s on both wheels of hibre2bis.
  const int64_t id = rig.send("SetVelocity", velocity(0.25, 0, 0, 1.0));
  ASSERT_EQ(rig.wait(id, false).status, S::Accepted);
  rig.periods(50);
  EXPECT_EQ(rig.last_motors().q_ri, 2.5);
  EXPECT_EQ(rig.last_odometry().command_source, "SetVelocity");
  ASSERT_EQ(rig.module.status().n_activities, 1);
  EXPECT_EQ(rig.module.status().activities[0].state, "driving");
  rig.periods(51);  // 100 periods driven; the ramp down has begun
  EXPECT_NEAR(rig.last_motors().q_ri, 2.4, 1e-12);
  EXPECT_EQ(rig.module.status().activities[0].state, "stopping");
  EXPECT_EQ(rig.client.latest(id)->status, S::Accepted);
  rig.periods(24);  // 25 periods of ramp: at rest, DONE
  EXPECT_EQ(rig.last_motors().q_ri, 0);
  rt::Reply r = rig.wait(id);
  ASSERT_EQ(r.status, S::Done);
  hibre::odometry_t out{};
  ASSERT_TRUE(rt::decode(r.payload.data(), r.payload.size(), out));
  EXPECT_EQ(out.command_source, "SetVelocity");
  EXPECT_EQ(out.cmd_q_ri, 0);
  // The ramp down mirrors the ramp up: v * duration, as the hardware moved. The
  // encoders of the last non-zero command came back before the period that
  // sent zero, so the DONE output is the final pose.
  EXPECT_NEAR(rig.truth.x, 0.25, 1e-9);
  EXPECT_NEAR(out.x, 0.25, 1e-9);
  rig.periods(1);
  EXPECT_NEAR(rig.last_odometry().x, 0.25, 1e-9);
  EXPECT_EQ(rig.module.status().n_activities, 0);
  EXPECT_EQ(rig.last_odometry().command_source, "none");
}

TEST(BaseModule, SetVelocityHasPriorityOverTheInputWhileItRuns) {
  BaseRig rig;
  const int64_t id = rig.send("SetVelocity", velocity(0.0, 0.0, 0.0, 0.5));
  rig.wait(id, false);
  rig.periods_commanding(30, 3, 3);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
  EXPECT_EQ(rig.last_odometry().command_source, "SetVelocity");
  rig.periods_commanding(25, 3, 3);
  EXPECT_EQ(rig.wait(id).status, S::Done);
  rig.periods_commanding(1, 3, 3);
  EXPECT_EQ(rig.last_odometry().command_source, "input");
}

TEST(BaseModule, DisableInterruptsSetVelocityAtOnce) {
  BaseRig rig;
  const int64_t id = rig.send("SetVelocity", velocity(0.3, 0.2, 0, 5.0));
  rig.wait(id, false);
  rig.periods(40);
  ASSERT_GT(rig.last_motors().q_ri, 3);
  ASSERT_EQ(rig.call("Disable", Empty{}).status, S::Done);
  rig.periods(1);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
  EXPECT_EQ(rig.last_motors().q_le, 0);
  rt::Reply r = rig.wait(id);
  EXPECT_EQ(r.status, S::Error);
  EXPECT_EQ(r.exception, kDisabled);
  EXPECT_EQ(rig.module.status().n_activities, 0);
}

TEST(BaseModule, StopEndsSetVelocityWithARampedStop) {
  BaseRig rig;
  const int64_t id = rig.send("SetVelocity", velocity(0.3, 0, 0, 5.0));
  rig.wait(id, false);
  rig.periods(40);
  ASSERT_EQ(rig.call("Stop", Empty{}).status, S::Done);
  rig.periods(1);
  EXPECT_NEAR(rig.last_motors().q_ri, 2.9, 1e-12);
  rt::Reply r = rig.wait(id);
  EXPECT_EQ(r.status, S::Error);
  EXPECT_EQ(r.exception, kStopped);
  rig.periods(29);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
}

TEST(BaseModule, AbortAndANewSetVelocityInterruptTheRunningOne) {
  BaseRig rig;
  const int64_t first = rig.send("SetVelocity", velocity(0.3, 0, 0, 5.0));
  rig.wait(first, false);
  rig.periods(40);
  const int64_t second = rig.send("SetVelocity", velocity(0.1, 0, 0, 5.0));
  EXPECT_EQ(rig.wait(first).status, S::Interrupted);
  EXPECT_EQ(rig.wait(second, false).status, S::Accepted);
  rig.periods(30);
  EXPECT_EQ(rig.last_motors().q_ri, 1.0);  // from 3 down to the new 1 rad/s, no stop between
  hibre::abort_t a{};
  a.service = "SetVelocity";
  EXPECT_EQ(rig.call("Abort", a).status, S::Done);
  EXPECT_EQ(rig.wait(second).status, S::Interrupted);
  rig.periods(1);
  EXPECT_NEAR(rig.last_motors().q_ri, 0.9, 1e-12);  // ramped stop
}

TEST(BaseModule, SetVelocityBeyondTheLimitsIsRefusedBeforeItStarts) {
  BaseRig rig;
  EXPECT_EQ(rig.call("SetVelocity", velocity(0.7, 0, 0, 1)).exception, kLimit);   // 7 rad/s > 6
  EXPECT_EQ(rig.call("SetVelocity", velocity(0, 0, 1.5, 1)).exception, kLimit);   // pan 1.5 > 1.2
  EXPECT_EQ(rig.call("SetVelocity", velocity(0.1, 0, 0, -1)).exception, rt::exc::kInvalidArgument);
  EXPECT_EQ(rig.call("SetVelocity", velocity(std::nan(""), 0, 0, 1)).exception,
            rt::exc::kInvalidArgument);
  EXPECT_EQ(rig.module.status().n_activities, 0);
  rig.periods(5);
  EXPECT_EQ(rig.last_motors().q_ri, 0);
}

TEST(BaseModule, SetLimitsIsValidatedAndInForce) {
  BaseRig rig;
  hibre::base_limits_t l{};
  l.max_wheel_speed = 7;  // above hibre2bis's 6
  rt::Reply r = rig.call("SetLimits", l);
  EXPECT_EQ(r.exception, rt::exc::kInvalidArgument);
  EXPECT_NE(r.message.find("physical"), std::string::npos) << r.message;
  l.max_wheel_speed = -1;
  EXPECT_EQ(rig.call("SetLimits", l).exception, rt::exc::kInvalidArgument);
  l.max_wheel_speed = std::nan("");
  EXPECT_EQ(rig.call("SetLimits", l).exception, rt::exc::kInvalidArgument);
  l.max_wheel_speed = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rig.call("SetLimits", l).exception, rt::exc::kInvalidArgument);
  l = {};
  l.max_wheel_speed = 3;  // the others stay (0 keeps)
  l.max_wheel_accel = 5;
  ASSERT_EQ(rig.call("SetLimits", l).status, S::Done);
  rt::Reply p = rig.call("GetParameters", Empty{});
  hibre::text_t t{};
  ASSERT_TRUE(rt::decode(p.payload.data(), p.payload.size(), t));
  const auto values = nlohmann::json::parse(t.text);
  EXPECT_EQ(values["max_wheel_speed"], 3.0);
  EXPECT_EQ(values["max_wheel_accel"], 5.0);
  EXPECT_EQ(values["max_pan_rate"], 1.2);
  // In force: SetVelocity beyond 3 rad/s is refused, commands are scaled to it
  // and ramped at 5 rad/s^2.
  EXPECT_EQ(rig.call("SetVelocity", velocity(0.4, 0, 0, 1)).exception, kLimit);
  rig.periods_commanding(1, 6, 4);
  EXPECT_NEAR(rig.last_motors().q_ri, 0.05, 1e-12);
  rig.periods_commanding(100, 6, 4);
  EXPECT_DOUBLE_EQ(rig.last_motors().q_ri, 3);
  EXPECT_DOUBLE_EQ(rig.last_motors().q_le, 2);
}

TEST(BaseModule, OdometryFollowsASquareDrivenBySetVelocity) {
  BaseRig rig;
  // Sides of 1 m at 0.25 m/s, quarter turns at pi/4 rad/s: durations of whole periods.
  const robot::BasePose corners[] = {{1, 0, M_PI / 2}, {1, 1, M_PI}, {0, 1, -M_PI / 2}, {0, 0, 0}};
  for (const auto& c : corners) {
    for (const auto& v : {velocity(0.25, 0, 0, 4.0), velocity(0, M_PI / 4, 0, 2.0)}) {
      const int64_t id = rig.send("SetVelocity", v);
      ASSERT_EQ(rig.wait(id, false).status, S::Accepted);
      int n = 0;
      while (!rig.client.latest(id)->final()) {
        rig.periods(1);
        ASSERT_LT(++n, 1000);
      }
      ASSERT_EQ(rig.wait(id).status, S::Done);
    }
    rig.periods(1);  // the last encoders are in
    const auto& o = rig.last_odometry();
    EXPECT_NEAR(o.x, c.x, 1e-6);
    EXPECT_NEAR(o.y, c.y, 1e-6);
    EXPECT_NEAR(std::remainder(o.theta - c.theta, 2 * M_PI), 0, 1e-6);
    // And it agrees with the hardware's true pose (RK4 of eq. 13).
    EXPECT_NEAR(o.x, rig.truth.x, 1e-9);
    EXPECT_NEAR(o.y, rig.truth.y, 1e-9);
  }
  ASSERT_EQ(rig.call("ResetOdometry", Empty{}).status, S::Done);
  rig.periods(1);
  EXPECT_EQ(rig.last_odometry().x, 0);
  EXPECT_EQ(rig.last_odometry().theta, 0);
}

TEST(BaseModule, OdometryReportsMeasuredAndCommandedSpeeds) {
  BaseRig rig;
  rig.periods_commanding(40, 3, 1, 0.5);
  const auto& o = rig.last_odometry();
  // The encoders report the previous period's command.
  const double r = rig.geometry.wheel_radius, dy = rig.geometry.half_axle;
  EXPECT_DOUBLE_EQ(o.q_ri, 3);
  EXPECT_DOUBLE_EQ(o.q_le, 1);
  EXPECT_NEAR(o.v, r / 2 * (3 + 1), 1e-12);
  EXPECT_NEAR(o.w, r / (2 * dy) * (3 - 1), 1e-12);
  EXPECT_NEAR(o.pan_rate, 0.5, 1e-12);
  EXPECT_EQ(o.cmd_q_ri, 3);
  EXPECT_EQ(o.cmd_q_pan, 0.5);
}

TEST(BaseModule, NonFiniteInputsAreIgnoredAndCounted) {
  BaseRig rig;
  rig.periods_commanding(20, 1, 1);
  rig.periods_commanding(1, std::nan(""), 1);
  // Ignored: the previous command stays in force (and ages).
  EXPECT_EQ(rig.last_motors().q_ri, 1);
  hibre::hw_encoders_t bad{};
  bad.right_wheel_angle = std::numeric_limits<double>::infinity();
  rig.bus.publish(kDefaultEncodersChannel, bad);
  rig.client.spin(0);
  rig.hardware = false;  // no good encoders after the bad one
  rig.periods(1);
  rt::Reply r = rig.call("Statistics", Empty{});
  hibre::text_t t{};
  ASSERT_TRUE(rt::decode(r.payload.data(), r.payload.size(), t));
  const auto stats = nlohmann::json::parse(t.text);
  EXPECT_EQ(stats["bad_commands"], 1);
  EXPECT_EQ(stats["bad_encoders"], 1);
  EXPECT_TRUE(std::isfinite(rig.last_odometry().x));
}

TEST(BaseModule, TheRobotIsAParameterAndBringsItsLimits) {
  BaseRig rig;
  hibre::set_parameter_t p{};
  p.name = "robot";
  p.value_json = "\"no_such_robot\"";
  rt::Reply r = rig.call("SetParameter", p);
  EXPECT_EQ(r.exception, rt::exc::kInvalidArgument);
  EXPECT_NE(r.message.find("no_such_robot"), std::string::npos) << r.message;
  p.value_json = "\"/nonexistent/robot.yaml\"";
  EXPECT_EQ(rig.call("SetParameter", p).exception, rt::exc::kInvalidArgument);
  // pioneer_pan: 12 rad/s wheels of 0.0975 m: 1 m/s is within its limits.
  EXPECT_EQ(rig.call("SetVelocity", velocity(1.0, 0, 0, 0.1)).exception, kLimit);
  p.value_json = "\"pioneer_pan\"";
  ASSERT_EQ(rig.call("SetParameter", p).status, S::Done);
  const int64_t id = rig.send("SetVelocity", velocity(1.0, 0, 0, 0.5));
  EXPECT_EQ(rig.wait(id, false).status, S::Accepted);
  rig.periods(200);
  EXPECT_EQ(rig.wait(id).status, S::Done);
  // Its acceleration limit (5 rad/s^2) and wheel radius (0.0975 m) are in force:
  // 10.3 rad/s is not reached in 0.5 s, so the wheels ramp up for 0.5 s and down
  // for 0.5 s, turning a T^2 = 1.25 rad, which its odometry reads as 1.25 r.
  const robot::Geometry pioneer = robot::load_preset("pioneer_pan");
  const double T = 0.5, turned = pioneer.wheel_accel_max * T * T;
  EXPECT_NEAR(rig.right, turned, 1e-9);
  EXPECT_NEAR(rig.last_odometry().x, turned * pioneer.wheel_radius, 1e-9);
}

TEST(BaseModule, InterfaceListsServicesExceptionsPostersAndInputs) {
  BaseRig rig;
  const auto j = rig.spec.interface_json("base");
  std::vector<std::string> services;
  for (const auto& s : j["services"]) services.push_back(s["name"]);
  for (const char* name : {"Enable", "Disable", "Stop", "SetLimits", "ResetOdometry", "SetVelocity"})
    EXPECT_NE(std::find(services.begin(), services.end(), name), services.end()) << name;
  EXPECT_EQ(j["posters"][0]["channel"], "HIBRE/base/odometry");
  EXPECT_DOUBLE_EQ(rig.spec.period_s(), 0.01);
}

}  // namespace
}  // namespace hibre::base::testing
