#include "pancomp/pan_compensation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "checks/checks.hpp"

namespace hibre::pancomp {

using checks::require_finite;
using checks::require_positive;

const char* to_string(PanStatus status) { return status == PanStatus::ok ? "ok" : "singular"; }

PanCompensation compensate_pan(const InteractionMatrix& L, const RobotJacobian& J,
                               const Eigen::VectorXd& lambda_e, const Eigen::VectorXd& q_base,
                               double min_pan_effect) {
  require_positive(min_pan_effect, "pancomp: min_pan_effect", /*allow_zero=*/true);
  if (L.rows() == 0) throw std::invalid_argument("pancomp: interaction matrix L has no row");
  if (J.cols() < 2) {
    std::ostringstream msg;
    msg << "pancomp: robot Jacobian has " << J.cols()
        << " columns, expected the base's joints then the pan (at least 2)";
    throw std::invalid_argument(msg.str());
  }
  if (lambda_e.size() != L.rows()) {
    std::ostringstream msg;
    msg << "pancomp: Lambda e has size " << lambda_e.size() << ", expected " << L.rows()
        << " (one per row of L)";
    throw std::invalid_argument(msg.str());
  }
  if (q_base.size() != J.cols() - 1) {
    std::ostringstream msg;
    msg << "pancomp: base joint velocities have size " << q_base.size() << ", expected "
        << J.cols() - 1 << " (the Jacobian's columns but the last, the pan)";
    throw std::invalid_argument(msg.str());
  }
  require_finite(L, "pancomp: interaction matrix L");
  require_finite(J, "pancomp: robot Jacobian");
  require_finite(lambda_e, "pancomp: Lambda e");
  require_finite(q_base, "pancomp: base joint velocities");

  const Eigen::Index k = q_base.size();
  const Eigen::VectorXd pan_effect = L * J.col(k);                       // L J_c
  const Eigen::VectorXd target = lambda_e + L * (J.leftCols(k) * q_base);  // Lambda e + L J_r q_r

  PanCompensation out;
  out.pan_effect = pan_effect.norm();
  if (out.pan_effect < min_pan_effect || out.pan_effect == 0) {
    out.status = PanStatus::singular;
    out.q_pan = 0;
    out.residual = target;
    return out;
  }
  out.q_pan = -pan_effect.dot(target) / pan_effect.squaredNorm();
  out.residual = target + pan_effect * out.q_pan;
  return out;
}

double pan_for_real_motion(const InteractionMatrix& L, const RobotJacobian& J, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& q_base_real) {
  if (q.size() != J.cols()) {
    std::ostringstream msg;
    msg << "pancomp: joint command has size " << q.size() << ", expected " << J.cols() << " (the Jacobian's columns)";
    throw std::invalid_argument(msg.str());
  }
  require_finite(q, "pancomp: joint command");
  const Eigen::Index k = J.cols() - 1;
  if (q_base_real.size() != k) {
    std::ostringstream msg;
    msg << "pancomp: the base's real joint speeds have size " << q_base_real.size() << ", expected " << k;
    throw std::invalid_argument(msg.str());
  }
  const Eigen::VectorXd lag = q_base_real - q.head(k);
  const PanCompensation c = compensate_pan(L, J, Eigen::VectorXd::Zero(L.rows()), lag);
  return q(k) + c.q_pan;  // singular: c.q_pan = 0, q's pan unchanged
}

double pan_rate_cancelling_base_rotation(double q_ri, double q_le, double wheel_radius,
                                         double half_track) {
  if (!std::isfinite(q_ri) || !std::isfinite(q_le)) {
    std::ostringstream msg;
    msg << "pancomp: wheel speeds (" << q_ri << ", " << q_le << ") must be finite";
    throw std::invalid_argument(msg.str());
  }
  require_positive(wheel_radius, "pancomp: wheel radius r");
  require_positive(half_track, "pancomp: half track DY");
  return (q_le - q_ri) * wheel_radius / (2 * half_track);
}

}  // namespace hibre::pancomp
