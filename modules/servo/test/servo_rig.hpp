// The servo module on memq:// (hibre::rt::testing::Rig), fed synthetic
// features and odometry as the tracker and the base publish them, and the
// tasks the tests give it.
#pragma once
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <hibre/features_t.hpp>
#include <hibre/goto_object_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/servo_state_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "servo/servo_module.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::servo::testing {

using Status = rt::Reply::Status;

struct Rig : rt::testing::Rig {
  Rig() : rt::testing::Rig(make_spec()) { utime = 1000000; }
  rt::testing::Record<hibre::wheel_command_t> command_record = record_poster<hibre::wheel_command_t>("command");
  rt::testing::Record<hibre::servo_state_t> state_record = record_poster<hibre::servo_state_t>("servo");
  std::vector<hibre::wheel_command_t>& commands = *command_record;
  std::vector<hibre::servo_state_t>& states = *state_record;
  int64_t frame = 0;

  void period() {
    pump();
    periods(1);
  }
  // A features poster as the tracker would publish it, stamped now.
  void send_features(const std::vector<Eigen::Vector2d>& px, bool valid = true) {
    hibre::features_t f{};
    f.header.utime = utime;
    f.header.source = "tracker";
    f.frame_utime = ++frame;
    f.state = valid ? "tracking" : "lost";
    f.valid = valid;
    f.reason = valid ? "" : "dot 1: out_of_image";
    f.n_points = static_cast<int16_t>(px.size());
    for (size_t i = 0; i < px.size(); ++i) {
      hibre::feature_point_t p{};
      p.u = px[i].x();
      p.v = px[i].y();
      p.valid = valid || i != 1;
      p.status = p.valid ? "ok" : "out_of_image";
      f.points.push_back(p);
    }
    bus.publish(channel_of("features"), f);
  }
  void send_odometry(double pan) {
    hibre::odometry_t o{};
    o.header.utime = utime;
    o.pan = pan;
    bus.publish(channel_of("odometry"), o);
  }
  void set(const std::string& name, const std::string& json) {
    ASSERT_EQ(rt::testing::Rig::set(name, json).status, Status::Done);
  }
};

// The goal view of the 0.2 m 4-dot target 1 m ahead, with hibre-sim's intrinsics.
inline std::vector<Eigen::Vector2d> goal_pixels() { return {{260, 180}, {380, 180}, {380, 300}, {260, 300}}; }

inline hibre::gain_schedule_t exponential(double beta, double gamma, double delta) {
  hibre::gain_schedule_t g{};
  g.kind = "exponential";
  g.beta = beta;
  g.gamma = gamma;
  g.delta = delta;
  return g;
}
inline hibre::gain_schedule_t constant(double lambda) {
  hibre::gain_schedule_t g{};
  g.kind = "constant";
  g.value = lambda;
  return g;
}

inline hibre::goto_object_t diagonal_task() {
  hibre::goto_object_t t{};
  t.n_points = 4;
  for (const auto& p : goal_pixels()) t.s_star_px.push_back({p.x(), p.y()});
  t.z_star = 1.0;
  t.depth = "desired";
  t.solver = "svd";
  t.gain_shape = "diagonal";
  t.gain_u = exponential(1.5, 10, 0.2);
  t.gain_v = exponential(0.6, 8, 0.1);
  t.tolerance_px = 1.0;
  t.timeout_s = 30;
  return t;
}

inline hibre::goto_object_t scalar_task(double lambda) {
  hibre::goto_object_t t = diagonal_task();
  t.gain_shape = "scalar";
  t.gain = constant(lambda);
  t.gain_u = t.gain_v = hibre::gain_schedule_t{};
  return t;
}

// The target seen off its goal: shifted right, smaller (farther), a little skewed.
inline std::vector<Eigen::Vector2d> start_pixels() { return {{352, 205}, {402, 207}, {400, 256}, {350, 254}}; }

inline int64_t start(Rig& rig, const hibre::goto_object_t& task) {
  const int64_t id = rig.client.send("servo", "GotoObject", task);
  EXPECT_EQ(rig.wait(id, false).status, Status::Accepted);
  return id;
}

}  // namespace hibre::servo::testing
