// Pan compensation (eq. 10, 17, 18) on the Jacobian structure of eq. 15.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "eq15.hpp"
#include "pancomp/pan_compensation.hpp"
#include "servo/interaction.hpp"
#include "servo/servo_law.hpp"

namespace hibre::pancomp {
namespace {

using test::eq15_visp_axes;
using test::Hibre2BisGeometry;

struct Scene {
  Hibre2BisGeometry g;
  double pan = 0;
  InteractionMatrix L;
};

// Random geometry, pan angle and 4 points in view (true depths).
Scene random_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Scene sc;
  sc.g.r = 0.08 + 0.04 * std::abs(u(rng));
  sc.g.DY = 0.2 + 0.1 * std::abs(u(rng));
  sc.g.DX = 0.3 * u(rng);
  sc.g.a = 0.1 * u(rng);
  sc.g.b = 0.1 * u(rng);
  sc.pan = 1.2 * u(rng);
  Eigen::VectorXd s(8), Z(4);
  for (int i = 0; i < 8; ++i) s(i) = 0.4 * u(rng);
  for (int i = 0; i < 4; ++i) Z(i) = 1.9 + 1.1 * u(rng);
  sc.L = servo::points_interaction(s, Z);
  return sc;
}

// Image motion L J q of the features for wheels q_r and pan rate q_pan.
Eigen::VectorXd image_motion(const Scene& sc, const Eigen::Matrix<double, 6, 3>& J,
                             const Eigen::Vector2d& q_r, double q_pan) {
  return sc.L * J * Eigen::Vector3d(q_r(0), q_r(1), q_pan);
}

TEST(PancompEq15Fixture, OnlyTheRigidFormHasALeverArmFreeDifferenceOfRotations) {
  // The base's rotation screw minus the pan's is the translation DX * (unit
  // horizontal vector) for a rigid body, whatever a and b are.
  Hibre2BisGeometry g;
  for (double pan : {-0.7, 0.0, 0.4}) {
    for (bool rigid : {true, false}) {
      const Eigen::Matrix<double, 6, 3> J = test::eq15_paper_axes(g, pan, rigid);
      const Eigen::Matrix<double, 6, 1> base_rotation = (J.col(0) - J.col(1)) * g.DY / g.r;
      const Eigen::Matrix<double, 6, 1> diff = base_rotation - J.col(2);
      EXPECT_NEAR(diff.tail<3>().norm(), 0, 1e-15);
      if (rigid) {
        EXPECT_NEAR(diff.head<3>().norm(), std::abs(g.DX), 1e-14);
      } else {
        EXPECT_GT(std::abs(diff.head<3>().norm() - std::abs(g.DX)), 0.01);
      }
    }
  }
}

TEST(PanCompensation, Eq18IsEq10WithZeroErrorForAPureRotation) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 100; ++k) {
    Scene sc = random_scene(rng);
    sc.g.DX = 0;  // the base turns about the pan axis
    const double w = u(rng);
    const Eigen::Vector2d q_r(w, -w);
    const double eq18 = pan_rate_cancelling_base_rotation(q_r(0), q_r(1), sc.g.r, sc.g.DY);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
    // The rigid eq. 15 for any lever arm; the printed one where it is rigid (a = 0).
    for (bool rigid : {true, false}) {
      Scene scene = sc;
      if (!rigid) scene.g.a = 0;
      const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(scene.g, scene.pan, rigid);
      const PanCompensation eq10 = compensate_pan(scene.L, J, zero, q_r);
      ASSERT_EQ(eq10.status, PanStatus::ok);
      EXPECT_NEAR(eq10.q_pan, eq18, 1e-12 * std::max(1.0, std::abs(eq18)));
      // The compensated feature velocity is zero.
      EXPECT_LT(image_motion(scene, J, q_r, eq10.q_pan).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT(eq10.residual.cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(PanCompensation, PrintedEq15WithALeverArmDoesNotCancel) {
  // The misprint of eq. 15's second row shows: the pan of eq. 18 leaves image
  // motion for the printed matrix, none for the rigid one.
  std::mt19937 rng(22);
  Scene sc = random_scene(rng);
  sc.g.DX = 0;
  sc.g.a = 0.1;
  const Eigen::Vector2d q_r(1.0, -1.0);
  const double eq18 = pan_rate_cancelling_base_rotation(q_r(0), q_r(1), sc.g.r, sc.g.DY);
  EXPECT_LT(image_motion(sc, eq15_visp_axes(sc.g, sc.pan, true), q_r, eq18).norm(), 1e-12);
  EXPECT_GT(image_motion(sc, eq15_visp_axes(sc.g, sc.pan, false), q_r, eq18).norm(), 1e-3);
}

TEST(PanCompensation, Eq18KeepsTheCameraOrientationForAnyWheelSpeeds) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 50; ++k) {
    const Scene sc = random_scene(rng);
    const Eigen::Vector2d q_r(u(rng), u(rng));
    const double eq18 = pan_rate_cancelling_base_rotation(q_r(0), q_r(1), sc.g.r, sc.g.DY);
    for (bool rigid : {true, false}) {
      const Eigen::Matrix<double, 6, 1> screw =
          eq15_visp_axes(sc.g, sc.pan, rigid) * Eigen::Vector3d(q_r(0), q_r(1), eq18);
      EXPECT_LT(screw.tail<3>().cwiseAbs().maxCoeff(), 1e-14);
    }
  }
}

TEST(PanCompensation, Eq10LeavesTheLeastImageMotion) {
  // In general (forward motion, DX != 0) no pan rate cancels the image motion;
  // eq. 10 with e = 0 leaves less than eq. 18 and than any nearby pan rate.
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> u(-2, 2);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(8);
  for (int k = 0; k < 100; ++k) {
    const Scene sc = random_scene(rng);
    const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
    const Eigen::Vector2d q_r(u(rng), u(rng));
    const PanCompensation eq10 = compensate_pan(sc.L, J, zero, q_r);
    const double eq18 = pan_rate_cancelling_base_rotation(q_r(0), q_r(1), sc.g.r, sc.g.DY);
    const double best = image_motion(sc, J, q_r, eq10.q_pan).norm();
    EXPECT_NEAR(eq10.residual.norm(), best, 1e-12);
    EXPECT_LE(best, image_motion(sc, J, q_r, eq18).norm() + 1e-12);
    for (double d : {-1e-3, 1e-3}) {
      EXPECT_LT(best, image_motion(sc, J, q_r, eq10.q_pan + d).norm());
    }
    // Least squares: the residual is orthogonal to the pan's image motion.
    EXPECT_NEAR((sc.L * J.col(2)).dot(eq10.residual), 0, 1e-10);
  }
}

TEST(PanCompensation, Eq10SignCancelsWhereEq17AsPrintedDoubles) {
  std::mt19937 rng(25);
  Scene sc = random_scene(rng);
  sc.g.DX = 0;
  const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
  const Eigen::Vector2d q_r(0.8, -0.8);
  const PanCompensation eq10 = compensate_pan(sc.L, J, Eigen::VectorXd::Zero(8), q_r);
  const double eq17_as_printed = -eq10.q_pan;  // (L J_c)^+ (L J_r q_r), no minus sign
  const double base_only = image_motion(sc, J, q_r, 0).norm();
  EXPECT_GT(base_only, 1e-2);
  EXPECT_LT(image_motion(sc, J, q_r, eq10.q_pan).norm(), 1e-12 * base_only);
  EXPECT_NEAR(image_motion(sc, J, q_r, eq17_as_printed).norm(), 2 * base_only, 1e-12);
}

TEST(PanCompensation, WithAnErrorThePanServosAsTheServoLawWould) {
  // Base at rest: eq. 10 is the servo law (eq. 7) with the pan as only joint.
  std::mt19937 rng(26);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int k = 0; k < 30; ++k) {
    const Scene sc = random_scene(rng);
    const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
    servo::ServoInput in;
    in.s.resize(8);
    in.s_star.resize(8);
    for (int i = 0; i < 8; ++i) in.s(i) = u(rng), in.s_star(i) = u(rng);
    in.depth = Eigen::VectorXd::Constant(4, 1.5);
    in.depth_star = Eigen::VectorXd::Constant(4, 1.0);
    in.jacobian = J.col(2);
    servo::ServoOptions o;
    o.gain.u = servo::GainSchedule::exponential(1.0, 4.0, 0.3);
    o.gain.v = servo::GainSchedule::exponential(2.0, 4.0, 0.5);
    const servo::ServoOutput vs = servo::compute_servo_law(in, o);
    ASSERT_EQ(vs.status, servo::ServoStatus::ok);
    const Eigen::VectorXd lambda_e = vs.lambda.cwiseProduct(vs.error);
    const PanCompensation pc = compensate_pan(vs.interaction, J, lambda_e, Eigen::Vector2d::Zero());
    EXPECT_NEAR(pc.q_pan, vs.q_dot(0), 1e-12 * std::max(1.0, std::abs(pc.q_pan)));
  }
}

TEST(PanCompensation, ThePanOfACommandFollowsTheBaseMotionThatReallyHappens) {
  // The base makes wheels other than q's (lagging, or slowed by the safety
  // layer); the corrected pan leaves the image motion closest to what q
  // meant, exactly so where the difference is a rotation about the pan
  // axis, and q's own pan when the base does what q says.
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-3, 3), scale(0, 1);
  for (int k = 0; k < 100; ++k) {
    Scene sc = random_scene(rng);
    if (k % 2 == 0) sc.g.DX = 0;
    const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const Eigen::VectorXd meant = sc.L * J * q;
    EXPECT_NEAR(pan_for_real_motion(sc.L, J, q, q.head<2>()), q(2), 1e-12);
    const double a = scale(rng);
    const Eigen::Vector2d real = k % 4 < 2 ? Eigen::Vector2d(a * q.head<2>()) : Eigen::Vector2d(u(rng), u(rng));
    const double p = pan_for_real_motion(sc.L, J, q, real);
    const double left = (image_motion(sc, J, real, p) - meant).norm();
    EXPECT_LE(left, (image_motion(sc, J, real, q(2)) - meant).norm() + 1e-12);
    for (double d : {-1e-3, 1e-3}) EXPECT_LT(left, (image_motion(sc, J, real, p + d) - meant).norm());
    if (sc.g.DX == 0) {  // a pure base rotation difference: cancelled exactly
      const Eigen::Vector2d turn = q.head<2>() + Eigen::Vector2d(0.7, -0.7);
      EXPECT_LT((image_motion(sc, J, turn, pan_for_real_motion(sc.L, J, q, turn)) - meant).norm(),
                1e-12 * std::max(1.0, meant.norm()));
    }
  }
  const Scene sc = random_scene(rng);
  const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
  EXPECT_THROW(pan_for_real_motion(sc.L, J, Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)), std::invalid_argument);
  EXPECT_THROW(pan_for_real_motion(sc.L, J, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(pan_for_real_motion(sc.L, J, Eigen::Vector3d(0, std::nan(""), 0), Eigen::Vector2d(0, 0)),
               std::invalid_argument);
}

TEST(PanCompensation, APanThatMovesNothingIsSingular) {
  std::mt19937 rng(27);
  const Scene sc = random_scene(rng);
  Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
  J.col(2).setZero();
  const PanCompensation pc =
      compensate_pan(sc.L, J, Eigen::VectorXd::Ones(8), Eigen::Vector2d(1, 1));
  EXPECT_EQ(pc.status, PanStatus::singular);
  EXPECT_EQ(pc.q_pan, 0);
  EXPECT_EQ(pc.pan_effect, 0);
  EXPECT_STREQ(to_string(pc.status), "singular");
}

TEST(PanCompensation, RejectsBadInput) {
  std::mt19937 rng(28);
  const Scene sc = random_scene(rng);
  const Eigen::Matrix<double, 6, 3> J = eq15_visp_axes(sc.g, sc.pan, true);
  const Eigen::VectorXd le = Eigen::VectorXd::Zero(8);
  const Eigen::Vector2d q(0.1, 0.2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(compensate_pan(sc.L, J, le, q));
  EXPECT_THROW(compensate_pan(sc.L, J, Eigen::VectorXd::Zero(6), q), std::invalid_argument);
  EXPECT_THROW(compensate_pan(sc.L, J, le, Eigen::Vector3d(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(compensate_pan(sc.L, J.leftCols(1), le, Eigen::VectorXd::Zero(0)),
               std::invalid_argument);
  EXPECT_THROW(compensate_pan(InteractionMatrix(0, 6), J, Eigen::VectorXd::Zero(0), q),
               std::invalid_argument);
  EXPECT_THROW(compensate_pan(sc.L, J, le, Eigen::Vector2d(nan, 0)), std::invalid_argument);
  Eigen::Matrix<double, 6, 3> J_nan = J;
  J_nan(4, 2) = nan;
  EXPECT_THROW(compensate_pan(sc.L, J_nan, le, q), std::invalid_argument);
  EXPECT_THROW(compensate_pan(sc.L, J, le, q, -1), std::invalid_argument);

  EXPECT_THROW(pan_rate_cancelling_base_rotation(nan, 0, 0.1, 0.2), std::invalid_argument);
  EXPECT_THROW(pan_rate_cancelling_base_rotation(0, 0, 0, 0.2), std::invalid_argument);
  EXPECT_THROW(pan_rate_cancelling_base_rotation(0, 0, 0.1, -0.2), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::pancomp
