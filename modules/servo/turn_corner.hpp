#pragma once
// Turn-corner (issue 11), pure: the path round a wall's end and the base's
// command along it, as plain functions of the pose and an explicit state.
//
// The corner K is the wall's end on the floor (back-projected from the line
// tracker's end pixel, in the odometry frame), w the followed wall's
// direction of travel, and the side the wall's (left: the robot turns left
// round the end). The path, at the set radius R from K:
//   approach: the line parallel to the wall, R from it, up to abreast of K;
//   arc:      the circle of radius R about K, until the heading has turned
//             by the set angle (pi/2 round an L's corner, pi for a U turn);
//   exit:     straight on along the next face, R from it.
// The base advances at v and steers onto the path (a lateral and a heading
// term on top of the arc's curvature). The pan looks ahead at the next face,
// a point `look_ahead` along it from K, so that the line tracker finds it.
#include <string>

#include <Eigen/Core>

#include "robot/geometry.hpp"
#include "servo/wall_law.hpp"

namespace hibre::servo {

struct CornerPlan {
  Eigen::Vector2d corner{0, 0};    // K, odometry frame (m)
  Eigen::Vector2d wall_dir{1, 0};  // w, unit, the direction of travel along the followed wall
  WallSide side = WallSide::left;  // where the wall is: the direction of the turn
  double radius = 1.0;             // R (m)
  double angle = M_PI / 2;         // the heading change (rad, > 0)
};

// The plan from the robot's heading (w is turned to point along it) and the
// corner; throws std::invalid_argument on a non-finite value, R <= 0, an
// angle outside (0, pi], or a zero direction.
CornerPlan plan_corner(double heading, const Eigen::Vector2d& corner, const Eigen::Vector2d& wall_direction,
                       WallSide side, double radius, double angle);

struct TurnOptions {
  double speed = 0.25;       // v (m/s)
  double k_lateral = 4.0;    // 1/m^2: omega per metre off the path, per m/s of v
  double k_heading = 1.2;    // 1/s: omega per radian off the path's tangent
  double k_pan = 1.5;        // 1/s: pan rate per radian off the look-ahead bearing
  double look_ahead = 1.5;   // m along the next face from K
  double omega_max = 0.8;    // rad/s
  double pan_rate_max = 1.0; // rad/s
  double pan_min = -2.5, pan_max = 2.5;
};

enum class TurnPhase { approach, arc, exit };
const char* to_string(TurnPhase phase);

struct TurnState {
  TurnPhase phase = TurnPhase::approach;
  double swept = 0;       // rad turned on the arc so far (unwrapped)
  double last_bearing = 0;  // of the robot seen from K, at the last arc step
};

struct TurnCommand {
  Eigen::Vector3d twist{0, 0, 0};  // (v, omega, pan_rate)
  double lateral_error = 0;        // m, off the path (positive: toward the wall side)
  double heading_error = 0;        // rad, from the path's tangent
  double pan_target = 0;           // rad
};

// One period: updates the state (phase, swept angle) and gives the command.
// pose = (x, y, theta) in the odometry frame, pan the current pan angle.
TurnCommand turn_corner_step(const CornerPlan& plan, const TurnOptions& o, const robot::Geometry& g,
                             const Eigen::Vector3d& pose, double pan, TurnState& state);

// The heading the robot has after the turn (rad): w turned by the angle.
Eigen::Vector2d next_wall_direction(const CornerPlan& plan);

}  // namespace hibre::servo
