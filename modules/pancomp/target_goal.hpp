#pragma once
// Where the base should stand for the servo's goal view, from one image of
// the target: the goal that AVOID's goal mode steers to while the servo's
// blend mixes its q_rep in (eq. 11). Without it AVOID can only repulse, and
// a repulsion that opposes q_vs exactly is a fixed point of the blend (the
// robot stops in front of an obstacle that stands on the servo's way: seen
// in fig12's first layout, nav-gap and nav-field); goal mode's VFH+ heading
// and wall-following go around it, toward the same place the servo goes.
//
// The estimate: the target's depth Z from its apparent size (the mean
// distance of its points from their centroid, against s*'s at z*), its
// bearing from the centroid's x; the goal is z* short of the target along
// the line of sight, moved back by the camera's offset from C. It is only
// as good as that first-order reading, and need not be better: the servo,
// not AVOID, brings the camera to s*.
#include <optional>

#include <Eigen/Core>

#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"

namespace hibre::pancomp {

struct TargetGoal {
  Eigen::Vector2d goal;    // C at the goal view (odometry frame)
  Eigen::Vector2d target;  // the target's centre
  double depth = 0;
};

// s, s_star: normalized point features (same size, >= 2 points); z_star > 0.
// nullopt when the points coincide (no apparent size) or a value is not finite.
std::optional<TargetGoal> target_goal(const robot::Geometry& g, const robot::BasePose& odom, double pan,
                                      const Eigen::VectorXd& s, const Eigen::VectorXd& s_star, double z_star);

}  // namespace hibre::pancomp
