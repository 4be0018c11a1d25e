#pragma once
// Pan compensation of the paper's Sections III and V (eq. 8-10, 16-18): the
// base is driven by the obstacle avoidance, and the pan, the camera's own
// joint, is chosen so that the image still does what the visual servo wants.
//
// With the robot Jacobian split as J = [J_r J_c] (J_r: the base's joints, for
// hibre the right and left wheels; J_c: the pan), eq. 9 asks
//   L J_r q_r + L J_c q_pan = -Lambda e,
// which the pan alone can only meet in the least-squares sense:
//   q_pan = -(L J_c)^+ (Lambda e + L J_r q_r)                        (eq. 10)
// With one pan joint, L J_c is a 2n-vector c and (L J_c)^+ = c^T / (c^T c).
//
// Sign. Eq. 10 carries the minus sign that solving eq. 9 gives; eq. 17, the
// same formula written for Hibre2Bis, lost it in print. Eq. 10's sign is the
// right one: with e = 0 it cancels the base's image motion, eq. 17's doubles
// it (test/test_pan_compensation.cpp checks both).
//
// e = 0 (Lambda e = 0) asks the pan to cancel the base's image motion. The
// pan can cancel the base's rotation exactly, which for the kinematics of eq.
// 13 (theta_r_dot = r (q_ri - q_le) / (2 DY), and the camera's heading is
// theta_r + pan) is
//   q_pan = (q_le - q_ri) r / (2 DY)                                   (eq. 18)
// Eq. 10 with e = 0 equals eq. 18 when that cancels all image motion: the base
// only turns (q_ri = -q_le) about a vertical axis through the pan axis (DX =
// 0). Otherwise the base also translates the camera, no pan rate undoes that,
// and eq. 10 gives the pan rate that leaves the least image motion, eq. 18
// the one that leaves the camera's orientation fixed.
#include <Eigen/Core>

namespace hibre::pancomp {

using InteractionMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6>;
using RobotJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

enum class PanStatus {
  ok,
  singular,  // the pan does not move the features (||L J_c|| below threshold): q_pan = 0
};
const char* to_string(PanStatus status);

struct PanCompensation {
  PanStatus status = PanStatus::ok;
  double q_pan = 0;             // the pan rate (rad/s) of eq. 10
  double pan_effect = 0;        // ||L J_c||: image speed per unit pan rate
  Eigen::VectorXd residual;     // L J (q_r, q_pan) + Lambda e: what the pan could not achieve (2n)
};

// Eq. 10. L: 2n x 6 interaction matrix (servo/interaction.hpp). J: 6 x (k+1),
// its first k columns are the base's joints (J_r), its last the pan (J_c), in
// the camera frame. lambda_e: Lambda e (2n), zero for exact cancellation.
// q_base: the k base joint velocities, e.g. (q_ri, q_le) from the avoidance.
// Throws std::invalid_argument on mismatched sizes, NaN, or a negative
// threshold; a pan that does not move the features is PanStatus::singular.
PanCompensation compensate_pan(const InteractionMatrix& L, const RobotJacobian& J,
                               const Eigen::VectorXd& lambda_e, const Eigen::VectorXd& q_base,
                               double min_pan_effect = 1e-6);

// The pan of a joint command q = (q_base, q_pan) for the base motion that
// really happens. The base's limits make the wheels lag a command (its
// acceleration limit ramps them) or fall short of it (the safety layer's
// slowdown), while the pan follows its own command at once: a pan rate
// chosen for the commanded wheels then turns the camera against a base
// rotation that has not happened yet (nav-gap lost its target so: the pan at
// 1.2 rad/s, the base still turning at 0.03 rad/s). This is q_pan plus eq. 10
// with e = 0 on the difference between the base's real joint speeds and q's,
// so the image moves as q meant it to; q_pan itself when they agree or the
// pan does not move the features. Sizes and NaNs as compensate_pan.
double pan_for_real_motion(const InteractionMatrix& L, const RobotJacobian& J, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& q_base_real);

// Eq. 18: the pan rate that cancels the base's rotation, for wheel speeds
// q_ri, q_le (rad/s), wheel radius r (m) and DY (m), half the distance between
// the wheels (eq. 13). Throws std::invalid_argument on NaN or r, DY <= 0.
double pan_rate_cancelling_base_rotation(double q_ri, double q_le, double wheel_radius,
                                         double half_track);

}  // namespace hibre::pancomp
