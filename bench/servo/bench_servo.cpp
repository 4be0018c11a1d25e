#include "servo/bench_servo.hpp"

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/robot/vpPioneerPan.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include "servo/servo_law.hpp"

namespace hibre::servo {
namespace {

constexpr int kPoints = 4;
constexpr int kBatches = 201;
constexpr int kCallsPerBatch = 200;

// The task of one period: features drift a little from period to period, as
// they do in a servo, so that nothing is computed once and cached.
struct Task {
  Eigen::VectorXd s, depth, s_star, depth_star;
  double q_pan = 0.2;

  void at_period(int k) {
    const double t = 1e-3 * (k % 1000);
    for (int i = 0; i < kPoints; ++i) {
      const double cx = (i % 2 == 0 ? -0.1 : 0.1), cy = (i < 2 ? -0.1 : 0.1);
      s(2 * i) = cx * (1 + t) + 0.05 * t;
      s(2 * i + 1) = cy * (1 + t) - 0.02 * t;
      depth(i) = 1.5 - 0.3 * t;
    }
  }

  Task() : s(2 * kPoints), depth(kPoints), s_star(2 * kPoints), depth_star(kPoints) {
    for (int i = 0; i < kPoints; ++i) {
      s_star(2 * i) = i % 2 == 0 ? -0.15 : 0.15;
      s_star(2 * i + 1) = i < 2 ? -0.15 : 0.15;
      depth_star(i) = 1.0;
    }
    at_period(0);
  }
};

RobotJacobian pioneer_jacobian(const vpPioneerPan& robot) {
  const vpMatrix J = vpMatrix(robot.get_cVe()) * robot.get_eJe();
  RobotJacobian out(6, J.getCols());
  for (unsigned i = 0; i < 6; ++i) {
    for (unsigned j = 0; j < J.getCols(); ++j) out(i, j) = J[i][j];
  }
  return out;
}

// Median time of one call, in microseconds; `period(k)` runs period k and
// returns a value that is summed so the work cannot be optimized away.
double median_us(const std::function<double(int)>& period) {
  volatile double sink = 0;
  std::vector<double> per_call;
  per_call.reserve(kBatches);
  int k = 0;
  for (int b = 0; b < kBatches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    double acc = 0;
    for (int c = 0; c < kCallsPerBatch; ++c) acc += period(k++);
    const auto stop = std::chrono::steady_clock::now();
    sink = sink + acc;
    per_call.push_back(std::chrono::duration<double, std::micro>(stop - start).count() /
                       kCallsPerBatch);
  }
  return bench::median(per_call);
}

double time_ours(const ServoOptions& options) {
  Task task;
  vpPioneerPan robot;
  robot.set_eJe(task.q_pan);
  ServoInput in;
  in.s_star = task.s_star;
  in.depth_star = task.depth_star;
  in.jacobian = pioneer_jacobian(robot);
  return median_us([&](int k) {
    task.at_period(k);
    in.s = task.s;
    in.depth = task.depth;
    return compute_servo_law(in, options).q_dot(0);
  });
}

double time_visp() {
  Task task;
  vpPioneerPan robot;
  robot.set_eJe(task.q_pan);
  std::vector<std::unique_ptr<vpFeaturePoint>> current, desired;
  vpServo servo;
  servo.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  servo.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  servo.setLambda(0.5);
  for (int i = 0; i < kPoints; ++i) {
    current.push_back(std::make_unique<vpFeaturePoint>());
    desired.push_back(std::make_unique<vpFeaturePoint>());
    current.back()->buildFrom(task.s(2 * i), task.s(2 * i + 1), task.depth(i));
    desired.back()->buildFrom(task.s_star(2 * i), task.s_star(2 * i + 1), task.depth_star(i));
    servo.addFeature(*current.back(), *desired.back());
  }
  const vpVelocityTwistMatrix cVe = robot.get_cVe();
  const vpMatrix eJe = robot.get_eJe();
  return median_us([&](int k) {
    task.at_period(k);
    for (int i = 0; i < kPoints; ++i) {
      current[i]->buildFrom(task.s(2 * i), task.s(2 * i + 1), task.depth(i));
    }
    servo.set_cVe(cVe);
    servo.set_eJe(eJe);
    return servo.computeControlLaw()[0];
  });
}

}  // namespace

void bench_servo(bench::Report& report) {
  const double visp = time_visp();

  ServoOptions scalar;
  scalar.depth = DepthChoice::current;
  scalar.gain.shape = GainShape::scalar;
  scalar.gain.scalar = GainSchedule::constant(0.5);
  for (Solver solver : {Solver::svd, Solver::pseudo_inverse}) {
    scalar.solver = solver;
    report.add({std::string("servo law 4pt scalar const, ") + to_string(solver),
                time_ours(scalar), "us", visp, "vpServo CURRENT", "ratio < 1 (faster than ViSP)"});
  }

  ServoOptions diagonal;
  diagonal.depth = DepthChoice::current;
  diagonal.gain.shape = GainShape::diagonal;
  diagonal.gain.u = GainSchedule::exponential(1.0, 5.0, 0.3);
  diagonal.gain.v = GainSchedule::exponential(2.0, 5.0, 0.5);
  for (Solver solver : {Solver::svd, Solver::pseudo_inverse}) {
    diagonal.solver = solver;
    report.add({std::string("servo law 4pt diagonal eq.5, ") + to_string(solver),
                time_ours(diagonal), "us", visp, "vpServo CURRENT",
                "ratio < 1 (faster than ViSP)"});
  }
}

}  // namespace hibre::servo
