#pragma once
// What the camera sees of the floor: lines and points on the floor (z = 0 in
// the base frame B) and their images, for the robot's geometry at a pan angle.
// One implementation for every user: the servo's wall tasks (s* of follow-wall,
// the wall's end on the floor) and the line tracker's tests.
//
// Image lines are ViSP's vpFeatureLine parametrization, x cos(theta) +
// y sin(theta) = rho in normalized coordinates of the camera frame (x right,
// y down, z the optical axis; geometry.hpp). (rho, theta) and
// (-rho, theta + pi) are the same line: every function takes either, and
// same_line_nearest() picks the one nearest a reference, so that an error
// s - s* is small when the lines are close.
#include <optional>

#include <Eigen/Core>

#include "robot/angle.hpp"
#include "robot/geometry.hpp"

namespace hibre::robot {

struct ImageLine {
  double rho = 0;    // normalized image units
  double theta = 0;  // rad
};

// A plane A X + B Y + C Z + D = 0 in the camera frame; for a line, one that
// holds it and not the optical centre (D != 0), as vpFeatureLine asks.
struct CameraPlane {
  double A = 0, B = 0, C = 0, D = 0;
};

// The representative of `line` ((rho, theta) or (-rho, theta + pi), theta
// wrapped) whose theta is nearest reference.theta.
ImageLine same_line_nearest(const ImageLine& line, const ImageLine& reference);

// The floor in the camera frame at this pan angle.
CameraPlane floor_plane(const Geometry& g, double pan);

// The image of the floor line through point p with direction d (both in B,
// metres; d != 0), seen at this pan angle; theta in (-pi, pi] as ViSP's
// vpLine::projection gives it. Throws std::invalid_argument when the line's
// plane with the optical centre is degenerate.
ImageLine project_floor_line(const Geometry& g, double pan, const Eigen::Vector2d& p, const Eigen::Vector2d& d);

// The floor line behind an image line, in B: `point` is its nearest point
// to C, `direction` a unit vector along it, `distance` |point|. nullopt when
// the line lies at or above the horizon (its plane through the optical
// centre meets the floor in no line ahead of the camera).
struct FloorLine {
  Eigen::Vector2d point{0, 0};
  Eigen::Vector2d direction{1, 0};
  double distance = 0;
};
std::optional<FloorLine> floor_line_of(const Geometry& g, double pan, const ImageLine& line);

// The floor point behind the normalized image point (x, y), in B; nullopt
// at or above the horizon (y <= 0 for the level camera).
std::optional<Eigen::Vector2d> floor_point_of(const Geometry& g, double pan, double x, double y);

}  // namespace hibre::robot
