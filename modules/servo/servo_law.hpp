#pragma once
// The gain-scheduled IBVS law of the paper's Section II (eq. 2-7), as a pure
// function of plain data: no LCM, no threads, no clock.
//
//   e = s - s*                                        (eq. 3)
//   scalar gain:   q_dot = -lambda (L J)^+ e      (eq. 4), lambda from eq. 5 or another schedule
//   diagonal gain: L J q_dot = -Lambda e, solved in the least-squares sense,
//                  q_dot = -(L J)^+ Lambda e,  Lambda = diag(lambda_i(|e_i|))  (eq. 6-7)
//
// L is the stacked point interaction matrix (interaction.hpp) and J the robot
// Jacobian, an input: the 6 x m matrix mapping the m joint velocities (for
// hibre: right wheel, left wheel, pan rate; eq. 14-15) to the camera screw
// (v, omega) in the camera frame (x right, y down, z optical axis). With
// Lambda = lambda I this is ViSP's vpServo::EYEINHAND_L_cVe_eJe law with
// J = cVe * eJe.
#include <Eigen/Core>

#include "servo/gain_schedule.hpp"
#include "servo/interaction.hpp"

namespace hibre::servo {

using RobotJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Scalar gain on one error magnitude (eq. 4-5) or one gain per error component (eq. 6-7).
enum class GainShape { scalar, diagonal };
// What the scalar schedule is evaluated at: the paper's |e|_max (eq. 5), or
// ViSP's ||(L J)^+ e||_inf (vpServo evaluates its vpAdaptiveGain there).
enum class ScalarGainArgument { error_max, joint_velocity_max };
// pseudo_inverse: the explicit pseudo-inverse of eq. 4 by its classical
//   formula, (A^T A)^-1 A^T (or A^T (A A^T)^-1 when A has fewer rows than
//   columns), with A = L J. Cheap, but its error grows with cond(A)^2.
// svd: least-squares solve of eq. 6 by the SVD of A (Eigen's JacobiSVD), the
//   paper's preferred, more reliable method (minimum-norm when A is wide).
enum class Solver { pseudo_inverse, svd };

const char* to_string(GainShape shape);
const char* to_string(ScalarGainArgument argument);
const char* to_string(Solver solver);

struct GainConfig {
  GainShape shape = GainShape::diagonal;
  // shape == scalar: one gain for all components, lambda = scalar(argument).
  GainSchedule scalar = GainSchedule::constant(0.5);
  ScalarGainArgument scalar_argument = ScalarGainArgument::error_max;
  // shape == diagonal: lambda_{2i} = u(|e_{2i}|) for the x (u) component of
  // point i and lambda_{2i+1} = v(|e_{2i+1}|) for its y (v) component, so that,
  // as the paper suggests, v can be driven faster than u.
  GainSchedule u = GainSchedule::constant(0.5);
  GainSchedule v = GainSchedule::constant(0.5);
};

struct ServoOptions {
  DepthChoice depth = DepthChoice::desired;  // the paper's experiments use s*, z*
  Solver solver = Solver::svd;
  GainConfig gain;
  // A = L J is declared singular when its smallest singular value is below
  // min_singular_value or sigma_min / sigma_max below min_inverse_condition
  // (1e-6 is also ViSP's pseudo-inverse threshold).
  double min_singular_value = 1e-9;
  double min_inverse_condition = 1e-6;
};

// Throws std::invalid_argument when a threshold is negative or NaN. (Gain
// schedules validate themselves when built.)
void validate(const ServoOptions& options);

struct ServoInput {
  Eigen::VectorXd s;           // current features (x0, y0, x1, y1, ...), normalized coordinates
  Eigen::VectorXd depth;       // estimated depth Z (m) of each current point; for current, mean
  Eigen::VectorXd s_star;      // desired features, same layout as s
  Eigen::VectorXd depth_star;  // z* (m) of each desired point; for desired, mean
  RobotJacobian jacobian;      // 6 x m, joint velocities -> camera screw in the camera frame
};

enum class ServoStatus {
  ok,
  singular,  // L J is (near) rank-deficient: q_dot is zero; the module raises `singular`
};
const char* to_string(ServoStatus status);

struct ServoOutput {
  ServoStatus status = ServoStatus::ok;
  Eigen::VectorXd q_dot;            // m joint velocities (eq. 4 or 7); zero when singular
  Eigen::VectorXd error;            // e = s - s*, 2n
  double error_max = 0;             // |e|_max, for the task's tolerance test
  Eigen::VectorXd lambda;           // lambda_i of every component, 2n (all equal for a scalar gain)
  double gain_argument = 0;         // scalar gain: where its schedule was evaluated; 0 if diagonal
  Eigen::VectorXd singular_values;  // of L J, descending, min(2n, m) of them
  double inverse_condition = 0;     // sigma_min / sigma_max (0 when L J is zero)
  InteractionMatrix interaction;    // the L used, 2n x 6 (pan compensation needs it too)
  ServoOptions options;             // the options this output was computed with
};

// One period of the law. Throws std::invalid_argument on bad input (sizes, NaN,
// depths <= 0, a Jacobian with no column, bad thresholds); a singular L J is
// not an error but ServoStatus::singular.
ServoOutput compute_servo_law(const ServoInput& input, const ServoOptions& options);

// The gains lambda_i for the error e under `gain` (diagonal: per component;
// scalar with error_max: |e|_max everywhere). Not defined for a scalar gain
// on joint_velocity_max, which needs the solve: throws std::invalid_argument.
Eigen::VectorXd component_gains(const Eigen::VectorXd& e, const GainConfig& gain);

}  // namespace hibre::servo
