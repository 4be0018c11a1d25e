#pragma once
// FollowWall's and TurnCorner's requests (hibre.follow_wall_t,
// hibre.turn_corner_t) as the cores' plain data. Every check happens here,
// before anything moves, so that a bad request is an ERROR reply naming the
// field (std::invalid_argument "FollowWall: speed is -1, expected ...").
#include <string>

#include <Eigen/Core>

#include <hibre/follow_wall_t.hpp>
#include <hibre/turn_corner_t.hpp>

#include "servo/turn_corner.hpp"
#include "servo/wall_law.hpp"

namespace hibre::servo {

enum class WallUntil { corner, distance };

struct FollowWallTask {
  WallSide side = WallSide::left;
  double wall_distance = 1.0;
  double pan = 0.8;
  double speed = 0.2;
  WallUntil until = WallUntil::corner;
  double distance = 0;  // until distance: to cover; until corner: the most (0: none)
  double corner_ahead = 0;  // until corner: how near the corner must be (0: any)
  Eigen::Vector2d lambda{0.5, 0.5};
  double ramp_s = 1.0;
  double timeout_s = 60;
};
FollowWallTask make_follow_wall_task(const hibre::follow_wall_t& r);

struct TurnCornerTask {
  WallSide side = WallSide::left;
  double radius = 1.0;
  double angle = M_PI / 2;
  TurnOptions options;  // speed and look_ahead from the request; the gains are the core's
  double exit_m = 1.0;
  double timeout_s = 60;
};
// The geometry's limits (omega from the wheel speed, pan rate and range) go into the options.
TurnCornerTask make_turn_corner_task(const hibre::turn_corner_t& r, const robot::Geometry& g);

}  // namespace hibre::servo
