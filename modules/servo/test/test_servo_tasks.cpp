// The servo module on memq:// (continued, see test_servo_module.cpp): the soft
// start, bad requests naming the field, and a closed loop on a kinematic robot
// that reaches the goal.
#include <cmath>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <hibre/empty_t.hpp>
#include <hibre/features_t.hpp>
#include <hibre/goto_object_t.hpp>
#include <hibre/goto_result_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/servo_state_t.hpp>
#include <hibre/set_parameter_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "servo/servo_module.hpp"
#include "servo_rig.hpp"

namespace hibre::servo {
namespace {

using namespace testing;  // NOLINT: the rig and its tasks
constexpr int64_t kPeriodUs = 50000;

TEST(ServoModule, SoftStartRampsTheCommandFromZero) {
  Rig rig;
  hibre::goto_object_t task = diagonal_task();
  task.ramp_s = 0.2;
  start(rig, task);
  for (int k = 0; k < 6; ++k) {
    rig.send_features(start_pixels());
    rig.send_odometry(0);
    rig.period();
    const hibre::servo_state_t& s = rig.states.back();
    const double scale = std::min(1.0, 0.05 * k / 0.2);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.command[j], scale * s.q_dot[j], 1e-12) << "period " << k;
  }
}

TEST(ServoModule, RefusesBadRequestsNamingTheField) {
  Rig rig;
  auto refused = [&](const hibre::goto_object_t& t, const std::string& field) {
    const rt::Reply r = rig.wait(rig.client.send("servo", "GotoObject", t));
    EXPECT_EQ(r.exception, rt::exc::kInvalidArgument);
    EXPECT_NE(r.message.find(field), std::string::npos) << r.message;
  };
  hibre::goto_object_t t = diagonal_task();
  t.depth = "actual";
  refused(t, "depth");
  t = diagonal_task();
  t.solver = "qr";
  refused(t, "solver");
  t = diagonal_task();
  t.gain_shape = "";
  refused(t, "gain_shape");
  t = diagonal_task();
  t.gain = constant(1);  // set, but a diagonal gain does not use it
  refused(t, "gain.kind");
  t = diagonal_task();
  t.gain_v.gamma = -1;
  refused(t, "gain_v");
  t = scalar_task(0.5);
  t.gain.kind = "quadratic";
  refused(t, "gain.kind");
  t = diagonal_task();
  t.z_star = 0;
  refused(t, "z_star");
  t = diagonal_task();
  t.s_star_px[1][0] = std::nan("");
  refused(t, "s_star_px[1][0]");
  t = diagonal_task();
  t.n_points = 1;
  t.s_star_px.resize(1);
  refused(t, "s_star_px");
  t = diagonal_task();
  t.tolerance_px = 0;
  refused(t, "tolerance_px");
  t = diagonal_task();
  t.ramp_s = -1;
  refused(t, "ramp_s");
  EXPECT_TRUE(rig.commands.empty());
  hibre::set_parameter_t p{};
  p.name = "robot";
  p.value_json = "\"no_such_robot\"";
  EXPECT_EQ(rig.wait(rig.client.send("servo", "SetParameter", p)).exception, rt::exc::kInvalidArgument);
}

// A kinematic robot (hibre2bis) in front of the target: the servo, fed the
// projected points and the pan angle, drives it to the goal view.
TEST(ServoModule, ClosedLoopOnAKinematicRobotReachesTheGoal) {
  Rig rig;
  const robot::Geometry g = robot::load_preset("hibre2bis");
  robot::BasePose pose{-0.6, 0.25, -0.1};
  double pan = 0.05;
  // The target plane x = 2.0 m, dots 0.2 m apart at the camera's height,
  // in the tracker's order as seen from -x: top-left is +y (the viewer's left).
  const double h = g.camera_height;
  const std::vector<Eigen::Vector3d> dots = {{2.0, 0.1, h + 0.1}, {2.0, -0.1, h + 0.1}, {2.0, -0.1, h - 0.1}, {2.0, 0.1, h - 0.1}};
  auto project = [&]() {
    const Eigen::Isometry3d c_T_w = robot::world_T_camera(g, pose, pan).inverse();
    std::vector<Eigen::Vector2d> px;
    for (const auto& d : dots) {
      const Eigen::Vector3d c = c_T_w * d;
      px.emplace_back(320 + 600 * c.x() / c.z(), 240 + 600 * c.y() / c.z());
    }
    return px;
  };
  hibre::goto_object_t task = diagonal_task();
  task.ramp_s = 0.5;
  const int64_t id = start(rig, task);
  double max_offcentre = 0;
  int periods = 0;
  for (; periods < 1200 && !rig.client.latest(id)->final(); ++periods) {
    const auto px = project();
    for (const auto& p : px) max_offcentre = std::max(max_offcentre, std::abs(p.x() - 320));
    rig.send_features(px);
    rig.send_odometry(pan);
    rig.period();
    const hibre::wheel_command_t& c = rig.commands.back();
    const robot::BaseTwist tw = robot::to_twist(g, {c.q_ri, c.q_le, c.q_pan});
    for (int k = 0; k < 10; ++k) {  // 50 ms in 5 ms steps
      pose.x += tw.v * std::cos(pose.theta) * 0.005;
      pose.y += tw.v * std::sin(pose.theta) * 0.005;
      pose.theta += tw.omega * 0.005;
      pan += tw.pan_rate * 0.005;
    }
  }
  const rt::Reply r = rig.wait(id);
  ASSERT_EQ(r.status, Status::Done) << r.exception << ": " << r.message;
  EXPECT_LT(max_offcentre, 300);  // in the 640-pixel image all along
  // The camera 1 m in front of the target, facing it.
  const Eigen::Isometry3d w_T_c = robot::world_T_camera(g, pose, pan);
  EXPECT_NEAR(w_T_c.translation().x(), 1.0, 0.02);
  EXPECT_NEAR(w_T_c.translation().y(), 0.0, 0.02);
  EXPECT_NEAR(pose.theta + pan, 0.0, 0.02);
  EXPECT_GT(periods, 20);
}

}  // namespace
}  // namespace hibre::servo
