#include "visp_oracle.hpp"

#include <memory>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/robot/vpPioneerPan.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpAdaptiveGain.h>
#include <visp3/vs/vpServo.h>

namespace hibre::servo::test {

Eigen::MatrixXd to_eigen(const vpMatrix& m) {
  Eigen::MatrixXd out(m.getRows(), m.getCols());
  for (unsigned i = 0; i < m.getRows(); ++i) {
    for (unsigned j = 0; j < m.getCols(); ++j) out(i, j) = m[i][j];
  }
  return out;
}

Eigen::VectorXd to_eigen(const vpColVector& v) {
  Eigen::VectorXd out(v.getRows());
  for (unsigned i = 0; i < v.getRows(); ++i) out(i) = v[i];
  return out;
}

RobotJacobian pioneer_pan_jacobian(double q_pan) {
  vpPioneerPan robot;
  robot.set_eJe(q_pan);
  const vpMatrix cVe(robot.get_cVe());
  return to_eigen(cVe * robot.get_eJe());
}

PioneerTask random_task(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> feature(-0.4, 0.4);
  std::uniform_real_distribution<double> depth(0.6, 3.0);
  std::uniform_real_distribution<double> pan(-1.0, 1.0);
  PioneerTask task;
  ServoInput& in = task.input;
  in.s.resize(2 * n);
  in.s_star.resize(2 * n);
  in.depth.resize(n);
  in.depth_star.resize(n);
  for (int i = 0; i < 2 * n; ++i) in.s(i) = feature(rng);
  for (int i = 0; i < 2 * n; ++i) in.s_star(i) = feature(rng);
  for (int i = 0; i < n; ++i) in.depth(i) = depth(rng);
  for (int i = 0; i < n; ++i) in.depth_star(i) = depth(rng);
  task.q_pan = pan(rng);
  in.jacobian = pioneer_pan_jacobian(task.q_pan);
  return task;
}

Eigen::MatrixXd visp_feature_interaction(const Eigen::VectorXd& s, const Eigen::VectorXd& Z) {
  const Eigen::Index n = Z.size();
  Eigen::MatrixXd L(2 * n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    vpFeaturePoint p;
    p.buildFrom(s(2 * i), s(2 * i + 1), Z(i));
    L.middleRows(2 * i, 2) = to_eigen(p.interaction());
  }
  return L;
}

namespace {

vpServo::vpServoIteractionMatrixType visp_type(DepthChoice choice) {
  switch (choice) {
    case DepthChoice::current:
      return vpServo::CURRENT;
    case DepthChoice::desired:
      return vpServo::DESIRED;
    case DepthChoice::mean:
      return vpServo::MEAN;
  }
  return vpServo::CURRENT;
}

// vpServo keeps pointers to its features: they live here as long as the task.
struct VispTask {
  std::vector<std::unique_ptr<vpFeaturePoint>> current, desired;
  vpServo servo;

  VispTask(const PioneerTask& task, DepthChoice choice) {
    const ServoInput& in = task.input;
    const Eigen::Index n = in.s.size() / 2;
    servo.setServo(vpServo::EYEINHAND_L_cVe_eJe);
    servo.setInteractionMatrixType(visp_type(choice), vpServo::PSEUDO_INVERSE);
    for (Eigen::Index i = 0; i < n; ++i) {
      current.push_back(std::make_unique<vpFeaturePoint>());
      desired.push_back(std::make_unique<vpFeaturePoint>());
      // vpServo::DESIRED never reads the current depth, CURRENT never the desired:
      // give them a valid one so that vpFeaturePoint does not complain.
      const double z = in.depth.size() == n ? in.depth(i) : 1.0;
      const double z_star = in.depth_star.size() == n ? in.depth_star(i) : 1.0;
      current.back()->buildFrom(in.s(2 * i), in.s(2 * i + 1), z);
      desired.back()->buildFrom(in.s_star(2 * i), in.s_star(2 * i + 1), z_star);
      servo.addFeature(*current.back(), *desired.back());
    }
    vpPioneerPan robot;
    robot.set_eJe(task.q_pan);
    servo.set_cVe(robot.get_cVe());
    servo.set_eJe(robot.get_eJe());
  }
};

}  // namespace

Eigen::MatrixXd visp_servo_interaction(const PioneerTask& task, DepthChoice choice) {
  VispTask visp(task, choice);
  return to_eigen(visp.servo.computeInteractionMatrix());
}

Eigen::VectorXd visp_control_law(const PioneerTask& task, DepthChoice choice,
                                 const vpAdaptiveGain& gain) {
  VispTask visp(task, choice);
  visp.servo.setLambda(gain);
  return to_eigen(visp.servo.computeControlLaw());
}

}  // namespace hibre::servo::test
