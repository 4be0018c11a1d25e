#pragma once
// A cheap atan2 with a known error bound, for deciding which candidates an
// exact test must look at (never for a value a command is computed from).
//
// Why: std::atan2 was a tenth of the avoid step (one per obstacle point, per
// step, for the open distances and the point memory), and there it only picks
// which headings or which side of the field of view a point falls on. A
// candidate range widened by more than the bound is a superset of the exact
// one; the exact per-candidate test then decides, so the results are those of
// std::atan2 bit for bit.
#include <algorithm>
#include <cmath>

namespace hibre::avoid {

// |coarse_atan2(y, x) - std::atan2(y, x)| stays below this (the test
// CoarseAngle.ErrorStaysWithinItsBound checks it on a dense set of angles).
constexpr double kCoarseAtan2Error = 2e-5;

// atan2 in [-pi, pi] from a degree-9 odd polynomial on [0, 1] (Abramowitz and
// Stegun 4.4.49, max error 1e-5 rad) and the octant's symmetries.
inline double coarse_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay), lo = std::min(ax, ay);
  if (!(hi > 0)) return 0;
  const double t = lo / hi, t2 = t * t;
  double a = t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (ay > ax) a = M_PI / 2 - a;
  if (x < 0) a = M_PI - a;
  return y < 0 ? -a : a;
}

}  // namespace hibre::avoid
