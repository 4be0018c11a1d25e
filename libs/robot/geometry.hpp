#pragma once
// The robot's geometry and limits: the model of the paper's Section V (Fig. 9,
// Fig. 10, eq. 13-15), a differential-drive base carrying a camera on a pan joint.
//
// Frames (all right-handed, metres, radians):
//  - world W: z up, the floor is z = 0.
//  - base B: origin at C, the midpoint of the two wheels' contact points (on the
//    floor), x forward, y to the left, z up. Its pose in W is BasePose {x, y, theta}.
//  - pan P: origin on the vertical pan axis, which passes through (DX, 0) in B;
//    P is B translated by DX and rotated about z by the pan angle (counter-
//    clockwise positive, seen from above; the paper's theta_pl - theta_r).
//  - camera: optical centre at (a, b, camera_height) in P (a forward along the
//    optical axis, b to the left), axes ViSP's: x right, y down, z along the
//    optical axis, which is horizontal and points along P's x.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace hibre::robot {

// The base's outline in B, for collisions: a circle (radius > 0) or a simple polygon.
struct Footprint {
  double radius = 0;                     // > 0: a circle of this radius centred on C
  std::vector<Eigen::Vector2d> polygon;  // else: vertices in B, counter-clockwise, >= 3

  bool is_circle() const { return radius > 0; }
  // Radius of the smallest circle centred on C that contains the footprint.
  double bounding_radius() const;
};

struct Geometry {
  std::string name = "unnamed";
  // Base (eq. 13).
  double wheel_radius = 0.1;  // r
  double half_axle = 0.25;    // DY: half the distance between the two wheels
  // Pan joint and camera (eq. 15).
  double pan_axis_forward = 0.2;  // DX: from C to the pan axis, along the base's x
  double camera_forward = 0.0;    // a: optical centre ahead of the pan axis, along the optical axis
  double camera_left = 0.0;       // b: optical centre left of the pan axis
  double camera_height = 1.0;     // optical centre above the floor
  Footprint footprint;
  // Limits, enforced by the base driver; the simulator stops the pan at its limits.
  double wheel_speed_max = 5.0;   // |q_ri|, |q_le| (rad/s)
  double wheel_accel_max = 10.0;  // |d q_ri / dt|, |d q_le / dt| (rad/s^2)
  double pan_min = -2.5;          // rad
  double pan_max = 2.5;           // rad
  double pan_rate_max = 1.0;      // |q_pl| (rad/s)
};

// An unusable geometry; field() is the offending key ("pan_min", "footprint.polygon").
class GeometryError : public std::invalid_argument {
 public:
  GeometryError(std::string field, std::string detail)
      : std::invalid_argument("robot geometry: '" + field + "' " + detail),
        field_(std::move(field)),
        detail_(std::move(detail)) {}
  const std::string& field() const { return field_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string field_;
  std::string detail_;
};

// Throws GeometryError naming the first field that is not usable
// (non-finite, non-positive where a length or limit must be, pan_min >= pan_max,
// a footprint that is neither a circle nor a simple polygon of >= 3 vertices).
void validate(const Geometry& g);

}  // namespace hibre::robot
