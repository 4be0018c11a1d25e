#pragma once
// The base module and a client in one process on memq://, with a stand-in for
// the hardware: every motor command is applied for one period (wheel angles and
// pan integrated, the true pose integrated with eq. 13 by RK4 as an oracle) and
// the encoders are published back, as the simulator does. The test steps the
// module's task by hand (hibre::rt::testing::Rig).
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include <hibre/hw_encoders_t.hpp>
#include <hibre/hw_motors_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "base/base_module.hpp"
#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::base::testing {

struct BaseRig : rt::testing::Rig {
  robot::Geometry geometry = robot::load_preset("hibre2bis");
  static constexpr int64_t kPeriodUs = 10000;

  // The hardware.
  bool hardware = true;  // false: no encoders published
  double right = 0, left = 0, pan = 0;
  robot::BasePose truth;
  std::vector<hibre::hw_motors_t> motors;
  std::vector<hibre::odometry_t> odometry;

  BaseRig() : Rig(make_spec()) {
    bus.subscribe(kDefaultMotorsChannel, [this](const rt::Message& m) {
      hibre::hw_motors_t cmd{};
      ASSERT_TRUE(rt::decode(m.data, m.size, cmd));
      motors.push_back(cmd);
      if (hardware) apply(cmd);
    });
    bus.subscribe("HIBRE/base/odometry", [this](const rt::Message& m) {
      hibre::odometry_t o{};
      ASSERT_TRUE(rt::decode(m.data, m.size, o));
      odometry.push_back(o);
    });
    publish_encoders();
  }

  void apply(const hibre::hw_motors_t& cmd) {
    const double dt = kPeriodUs * 1e-6;
    right += cmd.q_ri * dt;
    left += cmd.q_le * dt;
    pan += cmd.q_pan * dt;
    const Eigen::Vector3d q(cmd.q_ri, cmd.q_le, cmd.q_pan);
    const int n = 10;
    for (int i = 0; i < n; ++i) {
      const double h = dt / n;
      auto f = [&](double theta) -> Eigen::Vector4d { return robot::eq13_matrix(geometry, theta) * q; };
      const Eigen::Vector4d k1 = f(truth.theta), k2 = f(truth.theta + h / 2 * k1(2)),
                            k3 = f(truth.theta + h / 2 * k2(2)), k4 = f(truth.theta + h * k3(2));
      const Eigen::Vector4d d = (k1 + 2 * k2 + 2 * k3 + k4) / 6;
      truth = {truth.x + h * d(0), truth.y + h * d(1), truth.theta + h * d(2)};
    }
    last_speeds = cmd;
    publish_encoders();
  }
  void publish_encoders() {
    hibre::hw_encoders_t e{};
    e.utime = utime;
    e.right_wheel_angle = right;
    e.left_wheel_angle = left;
    e.pan_angle = pan;
    e.right_wheel_speed = last_speeds.q_ri;
    e.left_wheel_speed = last_speeds.q_le;
    e.pan_rate = last_speeds.q_pan;
    bus.publish(channel_of("encoders"), e);
  }
  hibre::hw_motors_t last_speeds{};

  // A command on the base's command input, as the servo would publish it.
  void command(double q_ri, double q_le, double q_pan = 0) {
    hibre::wheel_command_t c{};
    c.header.utime = utime;
    c.header.source = "test";
    c.q_ri = q_ri;
    c.q_le = q_le;
    c.q_pan = q_pan;
    feed("command", c);
  }

  // The same, publishing a command before each period.
  void periods_commanding(int n, double q_ri, double q_le, double q_pan = 0) {
    for (int i = 0; i < n; ++i) {
      command(q_ri, q_le, q_pan);
      periods(1);
    }
  }

  const hibre::hw_motors_t& last_motors() const { return motors.back(); }
  const hibre::odometry_t& last_odometry() const { return odometry.back(); }
};

}  // namespace hibre::base::testing
