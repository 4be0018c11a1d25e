#include "servo/servo_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "checks/checks.hpp"

namespace hibre::servo {

const char* to_string(GainShape shape) {
  return shape == GainShape::scalar ? "scalar" : "diagonal";
}

const char* to_string(ScalarGainArgument argument) {
  return argument == ScalarGainArgument::error_max ? "error_max" : "joint_velocity_max";
}

const char* to_string(Solver solver) {
  return solver == Solver::pseudo_inverse ? "pseudo_inverse" : "svd";
}

const char* to_string(ServoStatus status) {
  return status == ServoStatus::ok ? "ok" : "singular";
}

void validate(const ServoOptions& options) {
  checks::require_positive(options.min_singular_value, "servo: min_singular_value", /*allow_zero=*/true);
  checks::require_positive(options.min_inverse_condition, "servo: min_inverse_condition",
                   /*allow_zero=*/true);
  if (options.min_inverse_condition >= 1) {
    std::ostringstream msg;
    msg << "servo: min_inverse_condition is " << options.min_inverse_condition
        << ", expected a value in [0, 1) (sigma_min / sigma_max is at most 1)";
    throw std::invalid_argument(msg.str());
  }
}

Eigen::VectorXd component_gains(const Eigen::VectorXd& e, const GainConfig& gain) {
  Eigen::VectorXd lambda(e.size());
  if (gain.shape == GainShape::diagonal) {
    for (Eigen::Index i = 0; i < e.size(); ++i) {
      const GainSchedule& schedule = (i % 2 == 0) ? gain.u : gain.v;
      lambda(i) = schedule.evaluate(std::abs(e(i)));
    }
    return lambda;
  }
  if (gain.scalar_argument != ScalarGainArgument::error_max) {
    throw std::invalid_argument(
        "servo: component_gains is undefined for a scalar gain on joint_velocity_max");
  }
  const double e_max = e.size() > 0 ? e.cwiseAbs().maxCoeff() : 0.0;
  lambda.setConstant(gain.scalar.evaluate(e_max));
  return lambda;
}

namespace {

// Applies A^+ to right-hand sides by the chosen method, and gives A's singular
// values (descending) for the singularity check and the poster.
class TaskSolver {
 public:
  TaskSolver(const Eigen::MatrixXd& A, Solver solver) : A_(A), solver_(solver) {
    if (solver == Solver::svd) {
      svd_.compute(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
      singular_values_ = svd_.singularValues();
      return;
    }
    // Normal equations on the smaller Gram matrix; its eigenvalues are the
    // squared singular values of A (accurate down to ~1e-8 sigma_max, enough
    // for a threshold of 1e-6 on sigma_min / sigma_max).
    tall_ = A.rows() >= A.cols();
    gram_ = tall_ ? Eigen::MatrixXd(A.transpose() * A) : Eigen::MatrixXd(A * A.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram_, Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& ascending = eig.eigenvalues();
    singular_values_.resize(ascending.size());
    for (Eigen::Index i = 0; i < ascending.size(); ++i) {
      singular_values_(i) = std::sqrt(std::max(0.0, ascending(ascending.size() - 1 - i)));
    }
  }

  const Eigen::VectorXd& singular_values() const { return singular_values_; }

  // Call only once the singularity check has passed.
  Eigen::VectorXd apply_pseudo_inverse(const Eigen::VectorXd& rhs) {
    if (solver_ == Solver::svd) return svd_.solve(rhs);
    if (!llt_ready_) {
      llt_.compute(gram_);
      llt_ready_ = true;
    }
    if (tall_) return llt_.solve(A_.transpose() * rhs);
    return A_.transpose() * llt_.solve(rhs);
  }

 private:
  const Eigen::MatrixXd& A_;
  Solver solver_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::MatrixXd gram_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  bool tall_ = true;
  bool llt_ready_ = false;
  Eigen::VectorXd singular_values_;
};

void require_jacobian(const RobotJacobian& J) {
  if (J.cols() == 0) {
    throw std::invalid_argument(
        "servo: robot Jacobian has no column, expected 6 x m with m >= 1 joints");
  }
  checks::require_finite(J, "servo: robot Jacobian");
}

}  // namespace

ServoOutput compute_servo_law(const ServoInput& input, const ServoOptions& options) {
  validate(options);
  require_jacobian(input.jacobian);

  ServoOutput out;
  out.options = options;
  out.interaction =
      interaction_matrix(options.depth, input.s, input.depth, input.s_star, input.depth_star);
  out.error = input.s - input.s_star;
  out.error_max = out.error.cwiseAbs().maxCoeff();

  const Eigen::MatrixXd A = out.interaction * input.jacobian;
  TaskSolver solver(A, options.solver);
  out.singular_values = solver.singular_values();
  const double sigma_max = out.singular_values(0);
  const double sigma_min = out.singular_values(out.singular_values.size() - 1);
  out.inverse_condition = sigma_max > 0 ? sigma_min / sigma_max : 0.0;
  // A wide A (fewer error components than joints) has a null space the
  // minimum-norm solve handles; its min(2n, m) singular values are what count.
  const bool singular = sigma_min < options.min_singular_value ||
                        out.inverse_condition < options.min_inverse_condition;

  const GainConfig& gain = options.gain;
  const bool on_joint_velocity = gain.shape == GainShape::scalar &&
                                 gain.scalar_argument == ScalarGainArgument::joint_velocity_max;
  const Eigen::Index m = input.jacobian.cols();

  if (singular) {
    out.status = ServoStatus::singular;
    out.q_dot = Eigen::VectorXd::Zero(m);
    if (on_joint_velocity) {
      // The gain's argument needs the solve that is impossible here.
      out.lambda = Eigen::VectorXd::Constant(out.error.size(),
                                             std::numeric_limits<double>::quiet_NaN());
      out.gain_argument = std::numeric_limits<double>::quiet_NaN();
    } else {
      out.lambda = component_gains(out.error, gain);
      out.gain_argument = gain.shape == GainShape::scalar ? out.error_max : 0.0;
    }
    return out;
  }

  if (on_joint_velocity) {
    // ViSP's order: e1 = A^+ e, then lambda(||e1||_inf), q_dot = -lambda e1.
    const Eigen::VectorXd e1 = solver.apply_pseudo_inverse(out.error);
    out.gain_argument = e1.cwiseAbs().maxCoeff();
    const double lambda = gain.scalar.evaluate(out.gain_argument);
    out.lambda = Eigen::VectorXd::Constant(out.error.size(), lambda);
    out.q_dot = -lambda * e1;
    return out;
  }

  out.lambda = component_gains(out.error, gain);
  out.gain_argument = gain.shape == GainShape::scalar ? out.error_max : 0.0;
  out.q_dot = -solver.apply_pseudo_inverse(out.lambda.cwiseProduct(out.error));
  return out;
}

}  // namespace hibre::servo
