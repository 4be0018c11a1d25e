#include "pancomp/repulsive_command.hpp"

#include <cmath>
#include <stdexcept>

#include "robot/kinematics.hpp"
#include "servo/interaction.hpp"

namespace hibre::pancomp {

const char* to_string(PanLaw law) {
  switch (law) {
    case PanLaw::cancel: return "cancel";
    case PanLaw::decoupled: return "decoupled";
    case PanLaw::rotation: return "rotation";
  }
  return "?";
}

PanLaw pan_law_from_string(const std::string& name) {
  for (PanLaw l : {PanLaw::cancel, PanLaw::decoupled, PanLaw::rotation})
    if (name == to_string(l)) return l;
  throw std::invalid_argument("pan law '" + name + "': expected cancel, decoupled or rotation");
}

RepulsiveCommand repulsive_command(const robot::Geometry& g, PanLaw law, const RepulsiveInput& in) {
  if (!in.q_r.allFinite() || !std::isfinite(in.pan)) throw std::invalid_argument("q_r and pan must be finite");
  RepulsiveCommand out;
  out.q.head<2>() = in.q_r;
  const bool features = in.s.size() > 0;
  if (law == PanLaw::rotation || !features) {
    // Eq. 18: what keeps the camera's heading whatever the image shows.
    out.q(2) = pan_rate_cancelling_base_rotation(in.q_r(0), in.q_r(1), g.wheel_radius, g.half_axle);
    out.used = PanLaw::rotation;
    return out;
  }
  // Eq. 10 at the current features and depths, the Jacobian at the current pan.
  const InteractionMatrix L = servo::points_interaction(in.s, in.depth);
  const RobotJacobian J = robot::camera_jacobian(g, in.pan);
  Eigen::VectorXd lambda_e = Eigen::VectorXd::Zero(in.s.size());
  if (law == PanLaw::decoupled && in.lambda_e.size() > 0) {
    if (in.lambda_e.size() != in.s.size())
      throw std::invalid_argument("Lambda e has " + std::to_string(in.lambda_e.size()) + " components for " +
                                  std::to_string(in.s.size()) + " features");
    lambda_e = in.lambda_e;
  }
  const PanCompensation c = compensate_pan(L, J, lambda_e, in.q_r);
  out.q(2) = c.q_pan;
  out.used = law;
  out.status = c.status;
  out.pan_effect = c.pan_effect;
  out.residual_norm = c.residual.size() > 0 ? c.residual.norm() : 0.0;
  return out;
}

}  // namespace hibre::pancomp
