#pragma once
// ViSP as the independent oracle of the servo tests: random point-feature tasks
// on ViSP's vpPioneerPan robot, and the same quantities computed by ViSP's own
// vpFeaturePoint / vpServo.
#include <random>

#include <Eigen/Core>

#include "servo/servo_law.hpp"

class vpMatrix;
class vpColVector;
class vpAdaptiveGain;

namespace hibre::servo::test {

Eigen::MatrixXd to_eigen(const vpMatrix& m);
Eigen::VectorXd to_eigen(const vpColVector& v);

// vpPioneerPan's cVe * eJe at pan angle q_pan: joints (v_x, w_z, q_pan_dot).
RobotJacobian pioneer_pan_jacobian(double q_pan);

struct PioneerTask {
  ServoInput input;  // its jacobian is pioneer_pan_jacobian(q_pan)
  double q_pan = 0;
};

// A random task with n points: features in [-0.4, 0.4]^2 (normalized), depths
// in [0.6, 3] m, desired features and depths drawn the same way, and the
// vpPioneerPan Jacobian at a random pan angle in [-1, 1] rad.
PioneerTask random_task(std::mt19937& rng, int n);

// Stacked vpFeaturePoint::interaction() of features s at depths Z.
Eigen::MatrixXd visp_feature_interaction(const Eigen::VectorXd& s, const Eigen::VectorXd& Z);

// vpServo::computeInteractionMatrix() on the task's features with the
// interaction type matching `choice` (CURRENT, DESIRED, MEAN).
Eigen::MatrixXd visp_servo_interaction(const PioneerTask& task, DepthChoice choice);

// vpServo::computeControlLaw() with EYEINHAND_L_cVe_eJe, cVe and eJe from a
// vpPioneerPan at the task's pan angle, and the given gain.
Eigen::VectorXd visp_control_law(const PioneerTask& task, DepthChoice choice,
                                 const vpAdaptiveGain& gain);

}  // namespace hibre::servo::test
