// The control law against ViSP's vpServo (EYEINHAND_L_cVe_eJe on vpPioneerPan)
// for scalar gains, against a direct computation for the diagonal Lambda, and
// its singular and bad-input cases.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <gtest/gtest.h>
#include <visp3/vs/vpAdaptiveGain.h>

#include "servo/servo_law.hpp"
#include "visp_oracle.hpp"

namespace hibre::servo {
namespace {

using test::PioneerTask;
using test::random_task;

constexpr DepthChoice kChoices[] = {DepthChoice::current, DepthChoice::desired, DepthChoice::mean};
constexpr Solver kSolvers[] = {Solver::pseudo_inverse, Solver::svd};

// |a - b| within tol of the larger magnitude (velocities are O(1) here).
void expect_same_velocities(const Eigen::VectorXd& ours, const Eigen::VectorXd& ref,
                            double tol = 1e-9) {
  ASSERT_EQ(ours.size(), ref.size());
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  EXPECT_LT((ours - ref).cwiseAbs().maxCoeff(), tol * scale) << "ours " << ours.transpose()
                                                             << "\nref  " << ref.transpose();
}

ServoOptions scalar_options(DepthChoice choice, Solver solver, GainSchedule schedule,
                            ScalarGainArgument argument) {
  ServoOptions o;
  o.depth = choice;
  o.solver = solver;
  o.gain.shape = GainShape::scalar;
  o.gain.scalar = schedule;
  o.gain.scalar_argument = argument;
  return o;
}

TEST(ServoLaw, ScalarConstantGainMatchesVpServo) {
  std::mt19937 rng(11);
  for (DepthChoice choice : kChoices) {
    for (Solver solver : kSolvers) {
      for (int k = 0; k < 40; ++k) {
        const PioneerTask task = random_task(rng, 4);
        const double lambda = 0.1 + 0.05 * k;
        const ServoOutput out = compute_servo_law(
            task.input, scalar_options(choice, solver, GainSchedule::constant(lambda),
                                       ScalarGainArgument::error_max));
        ASSERT_EQ(out.status, ServoStatus::ok);
        expect_same_velocities(out.q_dot,
                               test::visp_control_law(task, choice, vpAdaptiveGain(lambda)));
      }
    }
  }
}

TEST(ServoLaw, ScalarAdaptiveGainMatchesVpServo) {
  // vpServo evaluates its vpAdaptiveGain at ||(L J)^+ e||_inf.
  std::mt19937 rng(12);
  for (DepthChoice choice : kChoices) {
    for (Solver solver : kSolvers) {
      for (int k = 0; k < 40; ++k) {
        const PioneerTask task = random_task(rng, 4);
        const double l0 = 4.0, linf = 0.4, slope = 30.0;
        const ServoOptions o =
            scalar_options(choice, solver, GainSchedule::from_adaptive_gain(l0, linf, slope),
                           ScalarGainArgument::joint_velocity_max);
        const ServoOutput out = compute_servo_law(task.input, o);
        ASSERT_EQ(out.status, ServoStatus::ok);
        const vpAdaptiveGain visp_gain(l0, linf, slope);
        expect_same_velocities(out.q_dot, test::visp_control_law(task, choice, visp_gain));
      }
    }
  }
}

TEST(ServoLaw, PaperScalarGainOnErrorMaxMatchesVpServoAtThatGain) {
  // Eq. 5 on |e|_max: ViSP's vpAdaptiveGain gives the gain's value there, and
  // vpServo with that constant gain gives the velocities.
  std::mt19937 rng(13);
  for (DepthChoice choice : kChoices) {
    for (int k = 0; k < 40; ++k) {
      const PioneerTask task = random_task(rng, 4);
      const double beta = 2.0, gamma = 5.0, delta = 0.3;
      const ServoOptions o =
          scalar_options(choice, Solver::svd, GainSchedule::exponential(beta, gamma, delta),
                         ScalarGainArgument::error_max);
      const ServoOutput out = compute_servo_law(task.input, o);
      const double e_max = (task.input.s - task.input.s_star).cwiseAbs().maxCoeff();
      const double lambda = vpAdaptiveGain(beta + delta, delta, beta * gamma).value_const(e_max);
      EXPECT_NEAR(out.gain_argument, e_max, 1e-15);
      EXPECT_NEAR(out.lambda(0), lambda, 1e-12);
      expect_same_velocities(out.q_dot,
                             test::visp_control_law(task, choice, vpAdaptiveGain(lambda)));
    }
  }
}

TEST(ServoLaw, DiagonalLambdaMatchesADirectComputation) {
  std::mt19937 rng(14);
  const double bu = 0.5, gu = 8.0, du = 0.2;  // slower on u
  const double bv = 2.0, gv = 4.0, dv = 0.6;  // faster on v
  for (DepthChoice choice : kChoices) {
    for (Solver solver : kSolvers) {
      for (int k = 0; k < 40; ++k) {
        const PioneerTask task = random_task(rng, 4);
        const ServoInput& in = task.input;
        ServoOptions o;
        o.depth = choice;
        o.solver = solver;
        o.gain.shape = GainShape::diagonal;
        o.gain.u = GainSchedule::exponential(bu, gu, du);
        o.gain.v = GainSchedule::exponential(bv, gv, dv);
        const ServoOutput out = compute_servo_law(in, o);
        ASSERT_EQ(out.status, ServoStatus::ok);

        // Direct: L from ViSP, Lambda from eq. 5 written out, the Moore-Penrose
        // inverse from a complete orthogonal decomposition.
        const Eigen::VectorXd e = in.s - in.s_star;
        Eigen::VectorXd lambda(e.size());
        for (Eigen::Index i = 0; i < e.size(); ++i) {
          lambda(i) = i % 2 == 0 ? bu * std::exp(-gu * std::abs(e(i))) + du
                                 : bv * std::exp(-gv * std::abs(e(i))) + dv;
        }
        const Eigen::MatrixXd A = test::visp_servo_interaction(task, choice) * in.jacobian;
        const Eigen::VectorXd q = -A.completeOrthogonalDecomposition().pseudoInverse() *
                                  lambda.asDiagonal() * e;
        expect_same_velocities(out.q_dot, q);
        EXPECT_LT((out.lambda - lambda).cwiseAbs().maxCoeff(), 1e-14);
        EXPECT_LT((out.error - e).cwiseAbs().maxCoeff(), 1e-15);
        EXPECT_DOUBLE_EQ(out.error_max, e.cwiseAbs().maxCoeff());
      }
    }
  }
}

TEST(ServoLaw, SingularValuesMatchAnIndependentSvd) {
  std::mt19937 rng(15);
  for (Solver solver : kSolvers) {
    for (int k = 0; k < 20; ++k) {
      const PioneerTask task = random_task(rng, 4);
      ServoOptions o;
      o.solver = solver;
      o.depth = DepthChoice::mean;
      const ServoOutput out = compute_servo_law(task.input, o);
      const Eigen::MatrixXd A =
          test::visp_servo_interaction(task, DepthChoice::mean) * task.input.jacobian;
      const Eigen::VectorXd sv = A.bdcSvd().singularValues();
      ASSERT_EQ(out.singular_values.size(), 3);
      EXPECT_LT((out.singular_values - sv).cwiseAbs().maxCoeff(), 1e-9 * sv(0));
      EXPECT_NEAR(out.inverse_condition, sv(2) / sv(0), 1e-8);
    }
  }
}

TEST(ServoLaw, OnePointThreeJointsIsSolvedExactly) {
  // 2 equations, 3 joints: the minimum-norm solution satisfies eq. 6 exactly.
  std::mt19937 rng(16);
  for (Solver solver : kSolvers) {
    for (int k = 0; k < 20; ++k) {
      const PioneerTask task = random_task(rng, 1);
      ServoOptions o;
      o.solver = solver;
      o.depth = DepthChoice::current;
      o.gain.u = GainSchedule::linear(1.5, 0.3, 0.2);
      o.gain.v = GainSchedule::linear(2.5, 0.6, 0.2);
      const ServoOutput out = compute_servo_law(task.input, o);
      ASSERT_EQ(out.status, ServoStatus::ok);
      ASSERT_EQ(out.singular_values.size(), 2);
      const Eigen::MatrixXd A = out.interaction * task.input.jacobian;
      EXPECT_LT((A * out.q_dot + out.lambda.cwiseProduct(out.error)).cwiseAbs().maxCoeff(), 1e-10);
      // Minimum norm: q_dot lies in the row space of A.
      const Eigen::VectorXd null = A.fullPivLu().kernel().col(0);
      EXPECT_LT(std::abs(null.dot(out.q_dot)), 1e-10 * null.norm());
    }
  }
}

TEST(ServoLaw, SingularTaskIsTypedNotThrown) {
  std::mt19937 rng(17);
  PioneerTask task = random_task(rng, 4);
  // A pan column that is the base-rotation column, negated: the pan and the
  // base rotation no longer move the camera independently, L J loses a rank.
  task.input.jacobian.col(2) = -task.input.jacobian.col(1);
  for (Solver solver : kSolvers) {
    ServoOptions o;
    o.solver = solver;
    const ServoOutput out = compute_servo_law(task.input, o);
    EXPECT_EQ(out.status, ServoStatus::singular);
    EXPECT_EQ(out.q_dot, Eigen::VectorXd::Zero(3));
    EXPECT_LT(out.inverse_condition, 1e-6);
    EXPECT_EQ(out.lambda.size(), 8);
  }
  // All four points at the same place: rank 2 < 3 joints.
  PioneerTask same = random_task(rng, 4);
  for (int i = 1; i < 4; ++i) {
    same.input.s.segment<2>(2 * i) = same.input.s.head<2>();
    same.input.s_star.segment<2>(2 * i) = same.input.s_star.head<2>();
    same.input.depth(i) = same.input.depth(0);
    same.input.depth_star(i) = same.input.depth_star(0);
  }
  ServoOptions o;
  o.gain.shape = GainShape::scalar;
  o.gain.scalar_argument = ScalarGainArgument::joint_velocity_max;
  const ServoOutput out = compute_servo_law(same.input, o);
  EXPECT_EQ(out.status, ServoStatus::singular);
  EXPECT_TRUE(std::isnan(out.gain_argument));
  // The absolute threshold alone also trips.
  ServoOptions strict;
  strict.min_inverse_condition = 0;
  strict.min_singular_value = 1e6;
  EXPECT_EQ(compute_servo_law(random_task(rng, 4).input, strict).status, ServoStatus::singular);
}

TEST(ServoLaw, SolversAgreeAndEchoOptions) {
  std::mt19937 rng(18);
  const PioneerTask task = random_task(rng, 4);
  ServoOptions o;
  o.gain.u = GainSchedule::exponential(1, 2, 3);
  o.solver = Solver::pseudo_inverse;
  const ServoOutput a = compute_servo_law(task.input, o);
  o.solver = Solver::svd;
  const ServoOutput b = compute_servo_law(task.input, o);
  expect_same_velocities(a.q_dot, b.q_dot, 1e-11);
  EXPECT_EQ(b.options.solver, Solver::svd);
  EXPECT_EQ(b.options.gain.u.describe(), "exponential(beta=1, gamma=2, delta=3)");
}

TEST(ServoLaw, RejectsBadInput) {
  std::mt19937 rng(19);
  const ServoInput good = random_task(rng, 4).input;
  const ServoOptions o;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(compute_servo_law(good, o));

  ServoInput bad = good;
  bad.jacobian.resize(6, 0);
  EXPECT_THROW(compute_servo_law(bad, o), std::invalid_argument);
  bad = good;
  bad.jacobian(3, 1) = nan;
  EXPECT_THROW(compute_servo_law(bad, o), std::invalid_argument);
  bad = good;
  bad.s(5) = nan;
  EXPECT_THROW(compute_servo_law(bad, o), std::invalid_argument);
  bad = good;
  bad.s_star.conservativeResize(6);
  EXPECT_THROW(compute_servo_law(bad, o), std::invalid_argument);
  bad = good;
  bad.depth_star(2) = -1;  // desired depth is what the default options read
  EXPECT_THROW(compute_servo_law(bad, o), std::invalid_argument);
  bad = good;
  bad.s.conservativeResize(7);
  EXPECT_THROW(compute_servo_law(bad, o), std::invalid_argument);

  ServoOptions bad_options;
  bad_options.min_inverse_condition = -1;
  EXPECT_THROW(compute_servo_law(good, bad_options), std::invalid_argument);
  bad_options.min_inverse_condition = 1;
  EXPECT_THROW(compute_servo_law(good, bad_options), std::invalid_argument);
  bad_options = ServoOptions();
  bad_options.min_singular_value = nan;
  EXPECT_THROW(compute_servo_law(good, bad_options), std::invalid_argument);
}

TEST(ServoLaw, ComponentGainsSeparateUAndV) {
  GainConfig g;
  g.shape = GainShape::diagonal;
  g.u = GainSchedule::constant(0.1);
  g.v = GainSchedule::linear(2.0, 1.0, 1.0);
  const Eigen::VectorXd e = (Eigen::VectorXd(4) << 0.3, -0.5, -0.2, 0.25).finished();
  const Eigen::VectorXd lambda = component_gains(e, g);
  EXPECT_DOUBLE_EQ(lambda(0), 0.1);
  EXPECT_DOUBLE_EQ(lambda(1), 1.5);
  EXPECT_DOUBLE_EQ(lambda(2), 0.1);
  EXPECT_DOUBLE_EQ(lambda(3), 1.75);
  g.shape = GainShape::scalar;
  g.scalar = GainSchedule::linear(2.0, 1.0, 1.0);
  EXPECT_EQ(component_gains(e, g), Eigen::VectorXd::Constant(4, 1.5));
  g.scalar_argument = ScalarGainArgument::joint_velocity_max;
  EXPECT_THROW(component_gains(e, g), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::servo
