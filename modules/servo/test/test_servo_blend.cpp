// The blend of eq. 11-12 in the servo module, on memq://: the pure servo when
// no q^rep comes, when AVOID is inactive or when q^rep is stale; with an
// active q^rep, q = mu q_vs + (1 - mu) q^rep, mu near mu_max far from the
// goal's centre of gravity and mu_min at it (eq. 12), logged in the poster.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <hibre/odometry_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/servo_state_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "servo_rig.hpp"

namespace hibre::servo {
namespace {

using namespace testing;  // NOLINT: the rig and its tasks

void send_qrep(Rig& rig, double q_ri, double q_le, double q_pan, bool active, int64_t stamp, double nearest = 0) {
  hibre::qrep_t q{};
  q.nearest_range = nearest;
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

// One period; the base's measured wheel speeds in the odometry are q_ri, q_le.
const hibre::servo_state_t& step(Rig& rig, const std::vector<Eigen::Vector2d>& px, double q_ri = 0,
                                 double q_le = 0) {
  rig.send_features(px);
  hibre::odometry_t o{};
  o.header.utime = rig.utime;
  o.pan = 0.1;
  o.q_ri = q_ri;
  o.q_le = q_le;
  rig.bus.publish(rig.channel_of("odometry"), o);
  rig.period();
  return rig.states.back();
}

// A period with the base's wheels where the previous period's command put
// them (the base followed it): the pan needs no correction for a lag.
const hibre::servo_state_t& steady(Rig& rig, const std::vector<Eigen::Vector2d>& px) {
  const hibre::servo_state_t first = step(rig, px);
  return step(rig, px, first.command[0], first.command[1]);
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
  const hibre::servo_state_t& s = steady(rig, moved(200, 60, 0.5));  // centroid 0.35 off (normalized)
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
  const hibre::servo_state_t& s = steady(rig, moved(0, 0, 0.7));
  ASSERT_TRUE(s.blending);
  EXPECT_GT(s.error_max_px, 10);
  EXPECT_DOUBLE_EQ(s.mu, 0.05);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(s.command[j], 0.05 * s.q_vs[j] + 0.95 * s.q_rep[j], 1e-12);
  // In between, eq. 12's reading: mu = 1 - exp(-|cog error| / scale).
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  const hibre::servo_state_t& m = step(rig, moved(30, 0, 0.7));
  EXPECT_NEAR(m.mu, 1 - std::exp(-(30.0 / 600) / 0.1), 1e-12);
}

TEST(ServoBlend, ThePanFollowsTheWheelsTheBaseReallyMakes) {
  // The base lags the command (at rest while the blend asks for a turn): the
  // pan does not turn for the base rotation that has not happened. The wheels
  // are eq. 11's whatever the base does; the pan is eq. 11's once the base
  // follows (above), and differs from it, toward turning less, while at rest.
  Rig rig;
  start(rig, diagonal_task());
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  const hibre::servo_state_t followed = steady(rig, moved(0, 0, 0.7));
  const double eq11 = 0.05 * followed.q_vs[2] + 0.95 * followed.q_rep[2];
  EXPECT_NEAR(followed.command[2], eq11, 1e-12);
  const hibre::servo_state_t& rest = step(rig, moved(0, 0, 0.7));
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(rest.command[j], followed.command[j], 1e-12);
  // The base's rotation that did not happen (eq. 13, hibre2bis: r = 0.1 m,
  // DY = 0.25 m) is what the pan no longer cancels: the correction is that
  // rotation, give or take what the pan axis' lever arm (DX) adds.
  const double missing = 0.1 * (followed.command[0] - followed.command[1]) / (2 * 0.25);
  ASSERT_GT(std::abs(missing), 0.5);
  EXPECT_NEAR(rest.command[2] - eq11, missing, 0.2 * std::abs(missing))
      << "eq. 11's pan " << eq11 << ", at rest " << rest.command[2];
}

TEST(ServoBlend, AfterABlendThePureServosPanFollowsTheWheelsTooBeforeItIsEq7s) {
  // AVOID runs but is inactive, the base at rest while q_vs asks for a turn.
  // Before any blend the pure servo is eq. 7's, pan included (fig02-05);
  // once a blend has been, the pan follows the wheels the base really makes:
  // where the blend ends, q_vs may ask a base going straight for a fast turn
  // that its acceleration limit delays, and a pan that turned at once for it
  // swept the target out of the tracker's windows (fig13, nav_fig13_moved).
  Rig rig;
  start(rig, diagonal_task());
  send_qrep(rig, 3, -3, 1, false, rig.utime);
  const hibre::servo_state_t before = step(rig, moved(0, 0, 0.7));
  ASSERT_FALSE(before.blending);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(before.command[j], before.q_dot[j]);
  send_qrep(rig, 3, -3, 1, true, rig.utime);
  ASSERT_TRUE(step(rig, moved(0, 0, 0.7)).blending);
  send_qrep(rig, 3, -3, 1, false, rig.utime);
  const hibre::servo_state_t after = step(rig, moved(0, 0, 0.7));
  ASSERT_FALSE(after.blending);
  for (int j = 0; j < 2; ++j) EXPECT_EQ(after.command[j], after.q_dot[j]);
  // The rotation the wheels did not make (eq. 13, hibre2bis: r = 0.1 m, DY = 0.25 m)
  // is what the pan no longer turns for, give or take the pan axis' lever arm.
  const double missing = 0.1 * (after.q_dot[0] - after.q_dot[1]) / (2 * 0.25);
  ASSERT_GT(std::abs(missing), 0.1);
  EXPECT_NEAR(after.command[2] - after.q_dot[2], missing, 0.2 * std::abs(missing));
  // The wheels where the command put them: eq. 7's pan again.
  const hibre::servo_state_t followed = step(rig, moved(0, 0, 0.7), after.command[0], after.command[1]);
  EXPECT_NEAR(followed.command[2], followed.q_dot[2], 0.05 * std::abs(missing));
}

TEST(ServoBlend, NearAnObstacleMuIsBoundedByTheClearance) {
  Rig rig;
  start(rig, diagonal_task());
  // Far from the goal's centre of gravity eq. 12 gives mu_max; at 0.1 m
  // (proximity_stop) the clearance bounds it to mu_min, half way (0.25 m) to
  // the middle, and from 0.4 m (proximity_free) not at all.
  const double clearances[] = {0.05, 0.1, 0.25, 0.4, 0.8};
  const double want[] = {0.05, 0.05, 0.5, 0.95, 0.95};
  for (int i = 0; i < 5; ++i) {
    send_qrep(rig, 3, -3, 1, true, rig.utime, clearances[i]);
    const hibre::servo_state_t& s = step(rig, moved(200, 60, 0.5));
    ASSERT_TRUE(s.blending);
    EXPECT_NEAR(s.mu, want[i], 1e-12) << "clearance " << clearances[i];
  }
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
