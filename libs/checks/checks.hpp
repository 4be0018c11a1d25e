#pragma once
// Input checks shared by the servo and pancomp cores (libs/checks). Bad input is the caller's
// fault (a malformed request, a NaN from a tracker), so every check throws
// std::invalid_argument with a message saying what is wrong and where; none
// aborts.
#include <string>

#include <Eigen/Core>

namespace hibre::checks {

// Throws unless every entry of m is finite; `what` names the quantity, e.g.
// "servo: s" (the message then gives the offending index).
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& what);

// Throws unless v is a finite scalar > 0 (or >= 0 when allow_zero).
void require_positive(double v, const std::string& what, bool allow_zero = false);

// Stacked point features s = (x0, y0, x1, y1, ...): non-empty, even size, finite.
// Returns the number of points.
int require_point_features(const Eigen::VectorXd& s, const std::string& what);

// Depths of n points: size n, finite, > 0 (a point behind or on the camera has
// no interaction matrix).
void require_depths(const Eigen::VectorXd& depth, int n, const std::string& what);

}  // namespace hibre::checks
