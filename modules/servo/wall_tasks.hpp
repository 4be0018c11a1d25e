#pragma once
// The servo's line tasks (issue 11): FollowWall and TurnCorner, declared into
// the servo's spec beside GotoObject (servo_module.cpp's make_spec()), so
// that every task of Fig. 14 drives the base through the same `command`
// poster, the same blend with AVOID (qrep_blend.hpp) and the same Stop.
//
//   input    line   hibre.line_t        HIBRE/lines/line (the line tracker's poster)
//   poster   wall   hibre.wall_state_t  HIBRE/servo/wall, every period of a line task
//   services FollowWall (hibre.follow_wall_t -> hibre.wall_result_t)
//            TurnCorner (hibre.turn_corner_t -> hibre.wall_result_t)
//   params   max_line_age_s, max_line_gap_s
//   raises   line_lost, no_odometry, timeout, singular, no_corner, line_not_found
#include <string>
#include <vector>

#include <hibre/odometry_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "runtime/spec.hpp"

namespace hibre::servo {

inline const char* const kLineLost = "line_lost";
inline const char* const kNoCorner = "no_corner";
inline const char* const kLineNotFound = "line_not_found";
inline const char* const kDefaultLineChannel = "HIBRE/lines/line";

// What the line tasks share with GotoObject (declared by make_spec()).
struct ServoHandles {
  rt::Param<std::string> robot;
  rt::Param<double> max_odometry_age_s, acquire_s;
  rt::Param<double> mu_scale, mu_min, mu_max, max_qrep_age_s, proximity_stop, proximity_free;
  rt::Param<std::string> blend_pan;
  rt::Poster<hibre::wheel_command_t> command;
  rt::Input<hibre::odometry_t> odometry;
  rt::Input<hibre::qrep_t> qrep;
};

// Declares the line input, the wall poster, their parameters, the exceptions
// and the two activities (each interrupts the servo's other tasks).
void declare_wall_tasks(rt::ModuleSpec& spec, const ServoHandles& handles);

// The servo's tasks that command the base but `self`: what a new one interrupts.
std::vector<std::string> servo_tasks_but(const std::string& self);

}  // namespace hibre::servo
