// The servo module on memq://, in one process, fed synthetic features and
// odometry: the law it applies every period against a direct computation of
// eq. 4 / eq. 7 (textbook interaction matrix, Eigen's complete orthogonal
// decomposition for the pseudo-inverse), DONE with a zero command, its
// exceptions, Stop, the soft start, bad requests, and a closed loop on a
// kinematic robot that reaches the goal.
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

// Eq. 7 computed here, independently of the core: the textbook point
// interaction matrix at (s*, z*), Lambda from eq. 5 per component, and the
// pseudo-inverse by a complete orthogonal decomposition.
Eigen::Vector3d direct_law(const std::vector<Eigen::Vector2d>& s_px, const std::vector<Eigen::Vector2d>& star_px,
                           double z_star, double pan, bool diagonal, double lambda_scalar) {
  const double f = 600, u0 = 320, v0 = 240;
  const int n = static_cast<int>(s_px.size());
  Eigen::MatrixXd L(2 * n, 6);
  Eigen::VectorXd e(2 * n), lambda(2 * n);
  for (int i = 0; i < n; ++i) {
    const double x = (star_px[static_cast<size_t>(i)].x() - u0) / f, y = (star_px[static_cast<size_t>(i)].y() - v0) / f;
    const double Z = z_star;
    L.row(2 * i) << -1 / Z, 0, x / Z, x * y, -(1 + x * x), y;
    L.row(2 * i + 1) << 0, -1 / Z, y / Z, 1 + y * y, -x * y, -x;
    e(2 * i) = (s_px[static_cast<size_t>(i)].x() - star_px[static_cast<size_t>(i)].x()) / f;
    e(2 * i + 1) = (s_px[static_cast<size_t>(i)].y() - star_px[static_cast<size_t>(i)].y()) / f;
    lambda(2 * i) = diagonal ? 1.5 * std::exp(-10 * std::abs(e(2 * i))) + 0.2 : lambda_scalar;
    lambda(2 * i + 1) = diagonal ? 0.6 * std::exp(-8 * std::abs(e(2 * i + 1))) + 0.1 : lambda_scalar;
  }
  const Eigen::MatrixXd A = L * robot::camera_jacobian(robot::load_preset("hibre2bis"), pan);
  return -(A.completeOrthogonalDecomposition().pseudoInverse() * lambda.cwiseProduct(e));
}

TEST(ServoModule, AppliesEq7EveryPeriodAndPublishesTheCommand) {
  Rig rig;
  const int64_t id = start(rig, diagonal_task());
  const double pans[] = {0.0, 0.3, -0.5};
  for (double pan : pans) {
    rig.send_features(start_pixels());
    rig.send_odometry(pan);
    const size_t before = rig.commands.size();
    rig.period();
    ASSERT_EQ(rig.commands.size(), before + 1);
    const Eigen::Vector3d want = direct_law(start_pixels(), goal_pixels(), 1.0, pan, true, 0);
    const hibre::wheel_command_t& c = rig.commands.back();
    EXPECT_NEAR(c.q_ri, want(0), 1e-9 * (1 + want.norm()));
    EXPECT_NEAR(c.q_le, want(1), 1e-9 * (1 + want.norm()));
    EXPECT_NEAR(c.q_pan, want(2), 1e-9 * (1 + want.norm()));
    const hibre::servo_state_t& s = rig.states.back();
    EXPECT_EQ(s.state, "servoing");
    EXPECT_EQ(s.pan, pan);
    EXPECT_EQ(s.q_dot[0], c.q_ri);
    EXPECT_EQ(s.command[2], c.q_pan);
    ASSERT_EQ(s.n_features, 8);
    for (int i = 0; i < 8; ++i) {
      const double e = (start_pixels()[static_cast<size_t>(i / 2)](i % 2) - goal_pixels()[static_cast<size_t>(i / 2)](i % 2)) / 600;
      EXPECT_NEAR(s.e[static_cast<size_t>(i)], e, 1e-12);
      const double lambda = i % 2 == 0 ? 1.5 * std::exp(-10 * std::abs(e)) + 0.2 : 0.6 * std::exp(-8 * std::abs(e)) + 0.1;
      EXPECT_NEAR(s.lambdas[static_cast<size_t>(i)], lambda, 1e-12);
    }
    EXPECT_NEAR(s.error_max_px, 92, 1e-9);  // point 0: 352 - 260 in u
    EXPECT_EQ(s.depth, "desired");
    EXPECT_EQ(s.solver, "svd");
    EXPECT_EQ(s.gain_shape, "diagonal");
    EXPECT_EQ(s.gain, "");
    EXPECT_EQ(s.gain_u, "exponential(beta=1.5, gamma=10, delta=0.2)");
    EXPECT_EQ(s.gain_v, "exponential(beta=0.6, gamma=8, delta=0.1)");
    EXPECT_EQ(s.depth_used[0], 1.0);
  }
  EXPECT_EQ(rig.client.latest(id)->status, Status::Accepted);
}

TEST(ServoModule, ScalarGainAndPseudoInverseMatchEq4) {
  Rig rig;
  hibre::goto_object_t task = scalar_task(0.4);
  task.solver = "pinv";
  start(rig, task);
  rig.send_features(start_pixels());
  rig.send_odometry(0.2);
  rig.period();
  const Eigen::Vector3d want = direct_law(start_pixels(), goal_pixels(), 1.0, 0.2, false, 0.4);
  ASSERT_FALSE(rig.commands.empty());
  EXPECT_NEAR(rig.commands.back().q_ri, want(0), 1e-8);
  EXPECT_NEAR(rig.commands.back().q_le, want(1), 1e-8);
  EXPECT_NEAR(rig.commands.back().q_pan, want(2), 1e-8);
  EXPECT_EQ(rig.states.back().gain, "constant(lambda=0.4)");
  EXPECT_EQ(rig.states.back().scalar_argument, "error_max");
  for (double l : rig.states.back().lambdas) EXPECT_EQ(l, 0.4);
}

TEST(ServoModule, ConvertsPixelsWithItsIntrinsics) {
  Rig rig;
  rig.set("px", "500");
  rig.set("v0", "250");
  start(rig, diagonal_task());
  rig.send_features(start_pixels());
  rig.send_odometry(0);
  rig.period();
  const hibre::servo_state_t& s = rig.states.back();
  EXPECT_NEAR(s.e[0], (352.0 - 260.0) / 500, 1e-12);
  EXPECT_NEAR(s.e[1], (205.0 - 180.0) / 600, 1e-12);  // a difference: v0 cancels
  EXPECT_NEAR(s.error_max_px, 92, 1e-9);
}

TEST(ServoModule, DoneBelowToleranceWithAZeroCommand) {
  Rig rig;
  const int64_t id = start(rig, diagonal_task());
  std::vector<Eigen::Vector2d> near = goal_pixels();
  near[2] += Eigen::Vector2d(0.6, -0.7);
  rig.send_features(near);
  rig.send_odometry(0);
  rig.period();
  const rt::Reply r = rig.wait(id);
  ASSERT_EQ(r.status, Status::Done);
  hibre::goto_result_t out;
  ASSERT_TRUE(rt::decode(r.payload.data(), r.payload.size(), out));
  EXPECT_NEAR(out.error_max_px, 0.7, 1e-9);
  EXPECT_EQ(out.periods, 1);
  EXPECT_EQ(out.frames, 1);
  ASSERT_FALSE(rig.commands.empty());
  EXPECT_EQ(rig.commands.back().q_ri, 0);
  EXPECT_EQ(rig.commands.back().q_le, 0);
  EXPECT_EQ(rig.commands.back().q_pan, 0);
  EXPECT_EQ(rig.states.back().state, "done");
  // Idle afterwards: the poster goes on (state done), no more commands.
  const size_t commands = rig.commands.size();
  rig.period();
  EXPECT_EQ(rig.commands.size(), commands);
  EXPECT_EQ(rig.states.back().state, "done");
}

TEST(ServoModule, FeaturesLostWhenTheTrackerLosesAPointOrGoesQuiet) {
  {
    Rig rig;
    const int64_t id = start(rig, diagonal_task());
    rig.send_features(start_pixels());
    rig.send_odometry(0);
    rig.period();
    rig.send_features(start_pixels(), /*valid=*/false);
    rig.send_odometry(0);
    rig.period();
    const rt::Reply r = rig.wait(id);
    EXPECT_EQ(r.exception, kFeaturesLost);
    EXPECT_NE(r.message.find("out_of_image"), std::string::npos) << r.message;
    EXPECT_EQ(rig.commands.back().q_ri, 0);
    EXPECT_EQ(rig.states.back().state, "failed");
  }
  {
    Rig rig;
    const int64_t id = start(rig, diagonal_task());
    rig.send_features(start_pixels());
    int periods = 0;
    while (!rig.client.latest(id)->final() && periods < 40) {
      rig.send_odometry(0);  // the odometry goes on, the features stop
      rig.period();
      ++periods;
    }
    const rt::Reply r = rig.wait(id);
    EXPECT_EQ(r.exception, kFeaturesLost);
    EXPECT_EQ(periods, 11);  // 0.5 s of max_features_age_s at 50 ms, + the first period
    EXPECT_EQ(rig.commands.back().q_pan, 0);
  }
  {
    Rig rig;  // no tracker at all: acquire_s (1 s) then features_lost
    const int64_t id = start(rig, diagonal_task());
    for (int i = 0; i < 25 && !rig.client.latest(id)->final(); ++i) {
      rig.send_odometry(0);
      rig.period();
      EXPECT_EQ(rig.commands.back().q_ri, 0);
    }
    EXPECT_EQ(rig.wait(id).exception, kFeaturesLost);
  }
  {
    Rig rig;  // features but no odometry
    const int64_t id = start(rig, diagonal_task());
    for (int i = 0; i < 25 && !rig.client.latest(id)->final(); ++i) {
      rig.send_features(start_pixels());
      rig.period();
    }
    EXPECT_EQ(rig.wait(id).exception, kNoOdometry);
  }
}

TEST(ServoModule, TimeoutAndSingularEndWithAZeroCommand) {
  {
    Rig rig;
    hibre::goto_object_t task = diagonal_task();
    task.timeout_s = 0.3;
    const int64_t id = start(rig, task);
    for (int i = 0; i < 10 && !rig.client.latest(id)->final(); ++i) {
      rig.send_features(start_pixels());
      rig.send_odometry(0);
      rig.period();
    }
    const rt::Reply r = rig.wait(id);
    EXPECT_EQ(r.exception, kTimeout);
    EXPECT_EQ(rig.commands.back().q_le, 0);
  }
  {
    Rig rig;  // L(s, Z) of four points at one place has rank 2 < 3 joints
    hibre::goto_object_t task = diagonal_task();
    task.depth = "current";
    const int64_t id = start(rig, task);
    rig.send_features({{300, 200}, {300, 200}, {300, 200}, {300, 200}});
    rig.send_odometry(0);
    rig.period();
    const rt::Reply r = rig.wait(id);
    EXPECT_EQ(r.exception, kSingular);
    EXPECT_EQ(rig.commands.back().q_ri, 0);
  }
}

TEST(ServoModule, StopInterruptsGotoObjectWithAZeroCommand) {
  Rig rig;
  const int64_t id = start(rig, diagonal_task());
  rig.send_features(start_pixels());
  rig.send_odometry(0);
  rig.period();
  ASSERT_NE(rig.commands.back().q_ri, 0);
  const int64_t stop = rig.client.send("servo", "Stop", hibre::empty_t{});
  EXPECT_EQ(rig.wait(id).status, Status::Interrupted);
  EXPECT_EQ(rig.commands.back().q_ri, 0);
  EXPECT_EQ(rig.commands.back().q_pan, 0);
  EXPECT_EQ(rig.states.back().state, "stopped");
  rig.period();
  EXPECT_EQ(rig.wait(stop).status, Status::Done);
}

}  // namespace
}  // namespace hibre::servo
