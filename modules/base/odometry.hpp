#pragma once
// Odometry from the wheel encoders, a pure core. Between two readings each
// wheel turned by a known angle; with eq. 13 that is a forward distance
// ds = r/2 (d_ri + d_le) and a turn d_theta = r/(2 DY) (d_ri - d_le). Taking
// the motion in between as one arc of constant curvature (what constant wheel
// speeds give), the chord of that arc is exact:
//   x += ds sinc(d_theta/2) cos(theta + d_theta/2), likewise y with sin.
#include "robot/angle.hpp"
#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"

namespace hibre::base {

// The pose after moving ds (m) along an arc that turns by d_theta (rad) from
// `from`; theta wrapped to (-pi, pi].
robot::BasePose integrate_arc(const robot::BasePose& from, double ds, double d_theta);

// theta wrapped to (-pi, pi] (robot/angle.hpp).
using robot::wrap_angle;

class Odometry {
 public:
  // Uses the geometry's wheel radius and half axle; throws robot::GeometryError
  // when the geometry is not usable.
  explicit Odometry(const robot::Geometry& g);

  // Feeds the accumulated wheel angles (rad). The first reading only sets the
  // reference. A reading that is not finite is ignored and returns false.
  bool update(double right_wheel_angle, double left_wheel_angle);

  // Another robot's wheels from now on (the pose is kept); throws like the constructor.
  void set_geometry(const robot::Geometry& g);

  // Back to the origin (0, 0, 0); increments count from the last reading.
  void reset() { pose_ = {}; }

  const robot::BasePose& pose() const { return pose_; }
  bool has_reference() const { return has_reference_; }
  // Distance travelled by C since construction (m, forward minus backward).
  double distance() const { return distance_; }

 private:
  double wheel_radius_, half_axle_;
  robot::BasePose pose_;
  bool has_reference_ = false;
  double last_right_ = 0, last_left_ = 0;
  double distance_ = 0;
};

}  // namespace hibre::base
