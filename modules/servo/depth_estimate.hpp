#pragma once
// Depth of the current points for DepthChoice::current, from what the servo
// knows: the desired view (s*, z*) and the current one (s).
//
// The target's apparent size scales as 1 / depth. Its size is measured as the
// spread of its points, the RMS distance to their centroid in normalized
// coordinates, so every current point gets
//
//     Z = z* * spread(s*) / spread(s).
//
// This is exact for a planar target parallel to the image plane (the goal
// view of a go-to-object task and, approximately, every view of a distant
// target), and first-order otherwise: a square target turned by theta about
// a vertical axis looks narrower by about cos(theta), so Z comes out too large
// by about sqrt(2 / (1 + cos^2 theta)) (5 % at 25 degrees, 11 % at 40). It
// needs no model of the target beyond s* and z*, and no ordering or
// particular number of points (n >= 2).
#include <optional>

#include <Eigen/Core>

namespace hibre::servo {

// RMS distance of the points (x0, y0, x1, y1, ...) to their centroid.
double feature_spread(const Eigen::VectorXd& s);

// Z for every current point, or nothing when the current points (nearly)
// coincide: spread(s) < 1e-9 gives no usable depth. Throws
// std::invalid_argument on mismatched or odd sizes, a NaN, z_star <= 0, or
// desired points that coincide.
std::optional<Eigen::VectorXd> depth_from_apparent_size(const Eigen::VectorXd& s,
                                                        const Eigen::VectorXd& s_star,
                                                        double z_star);

}  // namespace hibre::servo
