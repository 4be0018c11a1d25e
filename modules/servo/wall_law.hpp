#pragma once
// The follow-wall law (issue 11; the paper's [32], [33]: Pissard-Gibollet and
// Rives' wall following by visual servoing), pure: plain data in and out.
//
// The feature is the wall/floor boundary, one image line s = (rho, theta)
// (line_interaction.hpp). Its desired value s* is the image of the wall face
// at the distance d* from the base's centre C, the base parallel to it and
// the pan at the chosen angle. The base advances at the set speed v*; the
// two other joints, the base's rotation omega and the pan rate, make e =
// s - s* decay:
//
//   s_dot = L J_v v* + L J_2 (omega, pan_rate)          (J = eq. 13-15, columns v | omega, pan)
//   (omega, pan_rate) = -(L J_2)^-1 (Lambda e + L J_v v*)
//
// so the feed-forward cancels what the advance does to the line. omega and
// the pan turn the camera about parallel vertical axes a lever arm apart
// (DX + a cos pan): the camera's lateral motion, hence the distance, is
// controlled through that arm, and the base's heading then settles parallel
// to the wall by itself (like a trailer behind a point that moves along a
// line: stable when advancing, the camera ahead of the axle).
#include <string>

#include <Eigen/Core>

#include "robot/geometry.hpp"
#include "servo/line_interaction.hpp"

namespace hibre::servo {

enum class WallSide { left, right };
const char* to_string(WallSide side);
// Throws std::invalid_argument naming the accepted values.
WallSide wall_side_from_string(const std::string& name);

// The image of the wall face at `distance` (m, from C, > 0) on `side`, the
// base parallel to it, seen at the pan angle `pan` (rad).
ImageLine wall_line_goal(const robot::Geometry& g, WallSide side, double distance, double pan);

struct FollowWallInput {
  ImageLine s;                          // the tracked line (either representative)
  ImageLine s_star;                     // wall_line_goal()
  double pan = 0;                       // the current pan angle (rad)
  double speed = 0;                     // v* (m/s)
  Eigen::Vector2d lambda{0.5, 0.5};     // Lambda's diagonal: rho, theta (1/s)
  double omega_max = 1.0;               // the rotation commands are scaled down together
  double pan_rate_max = 1.0;            // to stay within these (rad/s), keeping their ratio
  double min_inverse_condition = 1e-6;  // below: singular
};

struct FollowWallOutput {
  bool singular = false;             // L J_2 is not invertible: no rotation command
  Eigen::Vector3d twist{0, 0, 0};    // (v*, omega, pan_rate)
  Eigen::Vector2d error{0, 0};       // e = s - s*, theta wrapped, s the representative nearest s*
  double inverse_condition = 0;      // sigma_min / sigma_max of L J_2
  double scale = 1;                  // the factor applied to (omega, pan_rate) for the limits
};

// One period. Throws std::invalid_argument on a non-finite input or a
// non-positive limit or gain.
FollowWallOutput follow_wall_law(const robot::Geometry& g, const FollowWallInput& in);

}  // namespace hibre::servo
