#pragma once
// The mu-blend of the paper's Section IV (eq. 11-12): the command is a convex
// combination of the visual servo's q_vs (eq. 7) and the avoidance's q_rep,
//   q = mu q_vs + (1 - mu) q_rep                                     (eq. 11)
// with mu growing with the error of the target's centre of gravity, so that the
// servo takes over when the target drifts away from where it should be:
//   mu = 1 - exp(-|s_gc - s_gc*| / scale), clamped to [mu_min, mu_max]   (eq. 12)
//
// Our reading of eq. 12. The paper writes exp(-(s_gc - s_gc*)) for a 2D point;
// we take the Euclidean norm of the centroid error and divide it by `scale`,
// in the same units as the features (normalized coordinates in hibre, where a
// centroid 0.1 off is about 80 px at f = 800 px; pixels work too with a scale
// in pixels), so that mu reaches 1 - 1/e = 0.63 at an error of `scale`. The
// clamp keeps mu strictly inside (0, 1) as eq. 11 requires (the paper notes
// mu = 0 at s_gc = s_gc*, where the servo would be switched off).
//
// The pan. The paper's last paragraph of Section IV: the wheels' velocities
// are modified by the repulsive potential, while the arm's is still given by
// the visual servo. Two readings are offered:
//  PanSource::compensation (default): eq. 11 on every joint, with q_rep's pan
//    from eq. 10 (pan_compensation.hpp). Eq. 10 is linear in the base's
//    velocities and q_vs is the least-squares solution of eq. 6 over all
//    joints, so (for the same L, J and Lambda e, and L J of full column rank)
//    mu q_vs_pan + (1 - mu) q_rep_pan is exactly eq. 10 applied to the blended
//    wheel velocities: the pan does the visual servo's work given the base's
//    actual motion. test/test_mu_blend.cpp checks that identity.
//  PanSource::servo: wheels blended, pan = q_vs's pan (ignores the base's
//    repulsive motion).
#include <Eigen/Core>

namespace hibre::pancomp {

struct MuParameters {
  double scale = 0.1;     // centroid error at which mu = 0.63 before clamping (feature units)
  double mu_min = 0.05;   // 0 < mu_min <= mu_max < 1
  double mu_max = 0.95;
};
// Throws std::invalid_argument unless scale is finite > 0 and
// 0 < mu_min <= mu_max < 1.
void validate(const MuParameters& p);

// Centre of gravity of stacked point features (x0, y0, x1, y1, ...), in their units.
// Throws std::invalid_argument on an odd or empty size or a NaN.
Eigen::Vector2d feature_centroid(const Eigen::VectorXd& s);

// Eq. 12 for a centroid error norm >= 0 (throws on NaN or a negative norm).
// Non-decreasing in the error, mu_min at 0, mu_max for a large error.
double blend_weight(double centroid_error, const MuParameters& p);
// Eq. 12 from current and desired features (same size).
double blend_weight(const Eigen::VectorXd& s, const Eigen::VectorXd& s_star, const MuParameters& p);

enum class PanSource { compensation, servo };
const char* to_string(PanSource source);

// Eq. 11. q_vs and q_rep: the same joints, the pan last (hibre: q_ri, q_le,
// q_pan). Throws std::invalid_argument on mismatched sizes, fewer than 2
// joints, a NaN, or mu outside (0, 1).
Eigen::VectorXd blend(double mu, const Eigen::VectorXd& q_vs, const Eigen::VectorXd& q_rep,
                      PanSource pan_source = PanSource::compensation);

}  // namespace hibre::pancomp
