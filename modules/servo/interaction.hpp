#pragma once
// Interaction matrix of point features (paper eq. 1, Fig. 1), in ViSP's
// vpFeaturePoint convention: normalized coordinates x = X/Z, y = Y/Z of a point
// (X, Y, Z) in the camera frame (x right, y down, z along the optical axis), and
// s_dot = L * (v, omega) with the camera screw expressed in the camera frame.
//
// Features are stacked as s = (x0, y0, x1, y1, ...), so L has 2n rows and row 2i
// (2i+1) is the u (v) component of point i; the gain schedules of the servo law
// rely on that order.
#include <Eigen/Core>

namespace hibre::servo {

using InteractionMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6>;

// Which features and depths the interaction matrix is computed from (Fig. 1):
//  current: the current features s with an estimated depth per point;
//  desired: the desired features s* with z* (constant: can be computed once);
//  mean:    (L(s, Z) + L(s*, z*)) / 2, ViSP's vpServo::MEAN.
enum class DepthChoice { current, desired, mean };
const char* to_string(DepthChoice choice);
// Inverse of to_string; throws std::invalid_argument for an unknown name.
DepthChoice depth_choice_from_string(const char* name);

// The 2x6 interaction matrix of one point (x, y) at depth Z > 0:
//   [ -1/Z    0   x/Z   x*y    -(1+x^2)   y ]
//   [   0   -1/Z  y/Z  1+y^2    -x*y     -x ]
// No checks: the caller has validated (x, y, Z).
Eigen::Matrix<double, 2, 6> point_interaction(double x, double y, double Z);

// Stacked interaction matrix of n points s (size 2n) at depths Z (size n).
// Throws std::invalid_argument on odd or empty s, a wrong size of Z, a NaN, or
// a depth <= 0.
InteractionMatrix points_interaction(const Eigen::VectorXd& s, const Eigen::VectorXd& Z);

// Interaction matrix for the chosen depth. Only the depths the choice needs are
// read: `Z` (current depths) may be empty for `desired`, `Z_star` for `current`.
// s and s_star must have the same size. Throws std::invalid_argument otherwise.
InteractionMatrix interaction_matrix(DepthChoice choice, const Eigen::VectorXd& s,
                                     const Eigen::VectorXd& Z, const Eigen::VectorXd& s_star,
                                     const Eigen::VectorXd& Z_star);

}  // namespace hibre::servo
