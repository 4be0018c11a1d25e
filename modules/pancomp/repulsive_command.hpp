#pragma once
// q^rep = (q_r^rep, q_c^rep) of the paper's Sections III-IV: the base's
// repulsive wheel speeds from AVOID, and the pan rate that keeps the target's
// image where it is while the base obeys them (pan_compensation.hpp):
//  cancel:    eq. 10 with e = 0, the least image motion (exact cancellation
//             when the base only turns about the pan axis);
//  decoupled: eq. 10 with the servo's Lambda e (eq. 9-10 / 17 with eq. 10's
//             sign): the pan also does the visual servo's work;
//  rotation:  eq. 18, the camera's heading held (no features needed).
// Without usable features (the target not in view, no depth), cancel and
// decoupled fall back to eq. 18, and say so.
#include <string>

#include <Eigen/Core>

#include "pancomp/pan_compensation.hpp"
#include "robot/geometry.hpp"

namespace hibre::pancomp {

enum class PanLaw { cancel, decoupled, rotation };
const char* to_string(PanLaw law);
// Inverse of to_string; throws std::invalid_argument naming the choices.
PanLaw pan_law_from_string(const std::string& name);

struct RepulsiveInput {
  Eigen::Vector2d q_r{0, 0};  // q_r^rep: (q_ri, q_le) from AVOID (rad/s)
  double pan = 0;             // the pan angle the Jacobian is taken at (rad)
  Eigen::VectorXd s;          // normalized point features (x0, y0, ...); empty: none usable
  Eigen::VectorXd depth;      // one depth per point (m)
  Eigen::VectorXd lambda_e;   // Lambda e (2n) for decoupled; empty: 0
};

struct RepulsiveCommand {
  Eigen::Vector3d q{0, 0, 0};  // (q_ri, q_le, q_pan)
  PanLaw used = PanLaw::rotation;  // the law that gave q_pan (a fallback shows here)
  PanStatus status = PanStatus::ok;
  double pan_effect = 0;       // ||L J_c|| (0 for rotation)
  double residual_norm = 0;    // |L J q + Lambda e|: image motion left (0 for rotation: not computed)
};

// Throws std::invalid_argument on a NaN, mismatched sizes or a depth <= 0.
RepulsiveCommand repulsive_command(const robot::Geometry& g, PanLaw law, const RepulsiveInput& in);

}  // namespace hibre::pancomp
