// Closed-loop sanity: the law drives ViSP's vpPioneerPan camera to the desired
// view of four points. The test integrates the camera motion itself
// (camera screw J q_dot applied through ViSP's exponential map, pan angle
// integrated from q_dot), with the true depths and the true projection.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include "servo/servo_law.hpp"
#include "visp_oracle.hpp"

namespace hibre::servo {
namespace {

// Four corners of a 0.3 m square target, in the object frame.
std::vector<vpColVector> target_points() {
  std::vector<vpColVector> points;
  for (double x : {-0.15, 0.15}) {
    for (double y : {-0.15, 0.15}) points.push_back(vpColVector({x, y, 0.0, 1.0}));
  }
  return points;
}

void project(const vpHomogeneousMatrix& cMo, Eigen::VectorXd& s, Eigen::VectorXd& Z) {
  const std::vector<vpColVector> points = target_points();
  s.resize(2 * points.size());
  Z.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const vpColVector P = cMo * points[i];
    s(2 * i) = P[0] / P[2];
    s(2 * i + 1) = P[1] / P[2];
    Z(i) = P[2];
  }
}

struct LoopRun {
  double initial_error = 0, final_error = 0;
  double max_feature_abs = 0;  // how far from the image centre any feature went
  bool monotone = true;        // ||e|| never grew by more than 0.1 % in a step
  bool singular = false;
};

LoopRun servo_to_goal(const ServoOptions& options, int steps, double dt) {
  // Desired view: the target 1 m ahead, facing the camera. Start: a planar
  // displacement (rotation about the camera's vertical y axis, translation in
  // its x-z plane), which the robot's three joints can undo.
  const vpHomogeneousMatrix cdMo(0, 0, 1.0, 0, 0, 0);
  const vpHomogeneousMatrix cdMc0(0.25, 0, -0.5, 0, 0.3, 0);
  vpHomogeneousMatrix cMo = cdMc0.inverse() * cdMo;

  ServoInput in;
  project(cdMo, in.s_star, in.depth_star);
  double q_pan = 0;
  LoopRun run;
  double previous = -1;
  for (int k = 0; k < steps; ++k) {
    project(cMo, in.s, in.depth);
    in.jacobian = test::pioneer_pan_jacobian(q_pan);
    const ServoOutput out = compute_servo_law(in, options);
    if (out.status != ServoStatus::ok) {
      run.singular = true;
      return run;
    }
    const double norm = out.error.norm();
    if (k == 0) run.initial_error = norm;
    if (previous >= 0 && norm > previous * 1.001) run.monotone = false;
    previous = norm;
    run.final_error = norm;
    run.max_feature_abs = std::max(run.max_feature_abs, in.s.cwiseAbs().maxCoeff());

    const Eigen::Matrix<double, 6, 1> screw = in.jacobian * out.q_dot;
    vpColVector v(6);
    for (unsigned i = 0; i < 6; ++i) v[i] = screw(i);
    cMo = vpExponentialMap::direct(v, dt).inverse() * cMo;
    q_pan += out.q_dot(2) * dt;
  }
  return run;
}

TEST(ServoClosedLoop, ScalarGainWithTrueDepthConvergesMonotonically) {
  ServoOptions o;
  o.depth = DepthChoice::current;
  o.gain.shape = GainShape::scalar;
  o.gain.scalar = GainSchedule::constant(1.0);
  const LoopRun run = servo_to_goal(o, 500, 0.04);
  ASSERT_FALSE(run.singular);
  EXPECT_GT(run.initial_error, 0.2);
  EXPECT_LT(run.final_error, 1e-5 * run.initial_error);
  EXPECT_TRUE(run.monotone);
}

TEST(ServoClosedLoop, EveryDepthChoiceAndScheduleReachesTheGoal) {
  for (DepthChoice choice : {DepthChoice::current, DepthChoice::desired, DepthChoice::mean}) {
    for (GainShape shape : {GainShape::scalar, GainShape::diagonal}) {
      for (Solver solver : {Solver::pseudo_inverse, Solver::svd}) {
        ServoOptions o;
        o.depth = choice;
        o.solver = solver;
        o.gain.shape = shape;
        o.gain.scalar = GainSchedule::exponential(1.5, 5.0, 0.4);
        o.gain.u = GainSchedule::exponential(1.0, 5.0, 0.3);
        o.gain.v = GainSchedule::linear(2.0, 0.8, 0.2);
        const LoopRun run = servo_to_goal(o, 600, 0.04);
        SCOPED_TRACE(std::string(to_string(choice)) + " " + to_string(shape) + " " +
                     to_string(solver));
        ASSERT_FALSE(run.singular);
        EXPECT_LT(run.final_error, 1e-4 * run.initial_error);
        EXPECT_LT(run.max_feature_abs, 0.8);  // stayed in a wide field of view
      }
    }
  }
}

}  // namespace
}  // namespace hibre::servo
