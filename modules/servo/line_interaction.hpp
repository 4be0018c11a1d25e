#pragma once
// The line feature of follow-wall (issue 11): a straight line in the image in
// ViSP's vpFeatureLine parametrization, x cos(theta) + y sin(theta) = rho, in
// normalized coordinates of the camera frame (x right, y down, z optical axis;
// interaction.hpp), and its interaction matrix. The geometry that ties it to
// a line on the floor (the floor plane in the camera frame, the image of a
// floor line, the floor point or line behind an image point or line) is the
// robot's: robot/floor_view.hpp, named here for the servo's code.
#include <Eigen/Core>

#include "robot/floor_view.hpp"
#include "robot/geometry.hpp"

namespace hibre::servo {

using robot::CameraPlane;
using robot::floor_line_of;
using robot::floor_plane;
using robot::floor_point_of;
using robot::FloorLine;
using robot::ImageLine;
using robot::project_floor_line;
using robot::same_line_nearest;
using robot::wrap_angle;

// vpFeatureLine::interaction(): rows (rho, theta), columns the camera screw
// (v, omega) in the camera frame. Throws std::invalid_argument when |D| is
// below 1e-12 (the plane passes through the optical centre: no depth) or an
// input is not finite.
Eigen::Matrix<double, 2, 6> line_interaction(const ImageLine& line, const CameraPlane& plane);

// The task Jacobian of a line: d(rho, theta)/dt = line_interaction * J, with
// J = robot::camera_jacobian_twist(g, pan): columns (v, omega, pan_rate).
Eigen::Matrix<double, 2, 3> line_task_jacobian(const robot::Geometry& g, double pan, const ImageLine& line);

}  // namespace hibre::servo
