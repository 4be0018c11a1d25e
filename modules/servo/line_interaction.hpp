#pragma once
// The line feature of follow-wall (issue 11): a straight line in the image in
// ViSP's vpFeatureLine parametrization, x cos(theta) + y sin(theta) = rho, in
// normalized coordinates of the camera frame (x right, y down, z optical axis;
// interaction.hpp), its interaction matrix, and the geometry that ties it to
// a line on the floor: the floor plane in the camera frame, the image of a
// floor line, and the floor point (or line) behind an image point (or line).
//
// (rho, theta) and (-rho, theta + pi) are the same line; every function here
// takes either, and same_line_nearest() picks the one nearest a reference so
// that an error e = s - s* is small when the lines are close.
#include <optional>

#include <Eigen/Core>

#include "robot/geometry.hpp"

namespace hibre::servo {

struct ImageLine {
  double rho = 0;    // normalized image units
  double theta = 0;  // rad
};

// A plane A X + B Y + C Z + D = 0 in the camera frame; for a line, one that
// holds it and not the optical centre (D != 0), as vpFeatureLine asks.
struct CameraPlane {
  double A = 0, B = 0, C = 0, D = 0;
};

// vpFeatureLine::interaction(): rows (rho, theta), columns the camera screw
// (v, omega) in the camera frame. Throws std::invalid_argument when |D| is
// below 1e-12 (the plane passes through the optical centre: no depth) or an
// input is not finite.
Eigen::Matrix<double, 2, 6> line_interaction(const ImageLine& line, const CameraPlane& plane);

// The floor (z = 0 in the base frame) in the camera frame at this pan angle.
CameraPlane floor_plane(const robot::Geometry& g, double pan);

// The image of the floor line through point p with direction d (both in the
// base frame B, metres; d != 0), seen at this pan angle; theta in (-pi, pi]
// as ViSP's vpLine::projection gives it. Throws std::invalid_argument when
// the line's plane with the optical centre is degenerate.
ImageLine project_floor_line(const robot::Geometry& g, double pan, const Eigen::Vector2d& p,
                             const Eigen::Vector2d& d);

// The representative of `line` ((rho, theta) or (-rho, theta + pi), theta
// wrapped) whose theta is nearest reference.theta.
ImageLine same_line_nearest(const ImageLine& line, const ImageLine& reference);

// theta wrapped into (-pi, pi].
double wrap_angle(double a);

// The floor line behind an image line, in the base frame: `point` is its
// nearest point to C, `direction` a unit vector along it, `distance` |point|.
// nullopt when the line lies at or above the horizon (its plane through the
// optical centre meets the floor in no line ahead of the camera).
struct FloorLine {
  Eigen::Vector2d point{0, 0};
  Eigen::Vector2d direction{1, 0};
  double distance = 0;
};
std::optional<FloorLine> floor_line_of(const robot::Geometry& g, double pan, const ImageLine& line);

// The floor point behind the normalized image point (x, y), in the base
// frame; nullopt at or above the horizon (y <= 0 for the level camera).
std::optional<Eigen::Vector2d> floor_point_of(const robot::Geometry& g, double pan, double x, double y);

// The task Jacobian of a line: d(rho, theta)/dt = line_interaction * J, with
// J = robot::camera_jacobian_twist(g, pan): columns (v, omega, pan_rate).
Eigen::Matrix<double, 2, 3> line_task_jacobian(const robot::Geometry& g, double pan, const ImageLine& line);

}  // namespace hibre::servo
