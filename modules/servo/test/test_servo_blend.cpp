// The blend of eq. 11-12 in the servo module, on memq://: the pure servo when
// no q^rep comes, when AVOID is inactive or when q^rep is stale; with an
// active q^rep, q = mu q_vs + (1 - mu) q^rep, mu near mu_max far from the
// goal's centre of gravity and mu_min at it (eq. 12), logged in the poster.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <hibre/qrep_t.hpp>
#include <hibre/servo_state_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "servo_rig.hpp"

namespace hibre::servo {
namespace {

using namespace testing;  // NOLINT: the rig and its tasks

void send_qrep(Rig& rig, double q_ri, double q_le, double q_pan, bool active, int64_t stamp) {
  hibre::qrep_t q{};
  q.header.utime = stamp;
  q.active = active;
  q.q_rep[0] = q_ri;
  q.q_rep[1] = q_le;
  q.q_rep[2] = q_pan;
  rig.bus.publish(rig.channel_of("qrep"), q);
}

// The goal's points moved by (du, dv) and scaled about their centre by k.
std::vector<Eigen::Vector2d> moved(double du, double dv, double k = 1.0) {
  std::vector<Eigen::Vector2d> p = goal_pixels();
  const Eigen::Vector2d c(320, 240);
  for (auto& x : p) x = c + k * (x - c) + Eigen::Vector2d(du, dv);
  return p;
}

const hibre::servo_state_t& step(Rig& rig, const std::vector<Eigen::Vector2d>& px) {
  rig.send_features(px);
  rig.send_odometry(0.1);
  rig.period();
  return rig.states.back();
}

TEST(ServoBlend, PureServoWithoutQRepOrWhenAvoidIsInactive) {
  Rig rig;
  start(rig, diagonal_task());
  const hibre::servo_state_t& s = step(rig, start_pixels());
  EXPECT_FALSE(s.blending);
  EXPECT_EQ(s.mu, 1.0);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(s.command[j], s.q_dot[j]);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(s.q_vs[j], s.q_dot[j]);
  send_qrep(rig, 3, -3, 1, /*active=*/false, rig.utime);
  const hibre::servo_state_t& t = step(rig, start_pixels());
  EXPECT_FALSE(t.blending) << "AVOID inactive: the pure servo";
  for (int j = 0; j < 3; ++j) EXPECT_EQ(t.command[j], t.q_dot[j]);
  EXPECT_EQ(rig.commands.back().q_ri, t.q_dot[0]);
}

TEST(ServoBlend, FarFromTheGoalsCentreOfGravityMuIsNearOne) {
  Rig rig;
  start(rig, diagonal_task());
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  const hibre::servo_state_t& s = step(rig, moved(200, 60, 0.5));  // centroid 0.35 off (normalized)
  ASSERT_TRUE(s.blending);
  EXPECT_DOUBLE_EQ(s.mu, 0.95) << "eq. 12 clamped at mu_max";
  const double want[3] = {3, -3, 1};
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(s.q_rep[j], want[j]);
    EXPECT_NEAR(s.command[j], 0.95 * s.q_vs[j] + 0.05 * want[j], 1e-12);
  }
  EXPECT_NEAR(rig.commands.back().q_le, s.command[1], 1e-15);
}

TEST(ServoBlend, AtTheGoalsCentreOfGravityAvoidanceDrives) {
  Rig rig;
  start(rig, diagonal_task());
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  // Same centre of gravity as s*, the target farther (smaller): e != 0, yet mu = mu_min.
  const hibre::servo_state_t& s = step(rig, moved(0, 0, 0.7));
  ASSERT_TRUE(s.blending);
  EXPECT_GT(s.error_max_px, 10);
  EXPECT_DOUBLE_EQ(s.mu, 0.05);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.command[j], 0.05 * s.q_vs[j] + 0.95 * s.q_rep[j], 1e-12);
  // In between, eq. 12's reading: mu = 1 - exp(-|cog error| / scale).
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  const hibre::servo_state_t& m = step(rig, moved(30, 0, 0.7));
  EXPECT_NEAR(m.mu, 1 - std::exp(-(30.0 / 600) / 0.1), 1e-12);
}

TEST(ServoBlend, AStaleQRepIsNotBlended) {
  Rig rig;
  start(rig, diagonal_task());
  send_qrep(rig, 3, -3, 1, true, rig.utime - 300000);  // 0.3 s old: beyond max_qrep_age_s
  const hibre::servo_state_t& s = step(rig, moved(0, 0, 0.7));
  EXPECT_FALSE(s.blending);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(s.command[j], s.q_dot[j]);
}

TEST(ServoBlend, TheServosPanOnlyWhenAsked) {
  Rig rig;
  rig.set("blend_pan", "\"servo\"");
  start(rig, diagonal_task());
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  const hibre::servo_state_t& s = step(rig, moved(0, 0, 0.7));
  ASSERT_TRUE(s.blending);
  EXPECT_EQ(s.command[2], s.q_vs[2]);
  EXPECT_NEAR(s.command[0], 0.05 * s.q_vs[0] + 0.95 * 3, 1e-12);
}

}  // namespace
}  // namespace hibre::servo
