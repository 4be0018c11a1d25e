#pragma once
// The avoid module ("avoid", executable hibre-avoid): AVOID's core
// (avoid.hpp) as a GenoM-style module. Its declaration is make_spec() in
// avoid_module.cpp:
//
//   inputs    scan      hibre.scan_t        HIBRE/sick/scan (the laser driver's poster)
//             odometry  hibre.odometry_t    HIBRE/base/odometry (the pose for the goal and
//                                           the point memory)
//   posters   avoid     hibre.avoid_state_t  for every scan: active, the repulsive force,
//                         the nearest obstacle, v, omega, q_r^rep, the mode, the goal
//             command   hibre.wheel_command_t  goal mode's wheel speeds (pan 0), every
//                         scan of a GotoGoal, then one zero
//   services  GotoGoal (activity, hibre.avoid_goal_t -> hibre.avoid_result_t): goal mode
//             to (x, y) in the odometry frame; DONE on arrival
//             Stop (activity): ends GotoGoal with a zero command
//   params    robot, the core's field and escape parameters (config.hpp), laser_x/y/yaw
//   period    25 ms (the laser's 40 Hz): one core step per new scan
//
// Without a goal the core runs in repulse mode: q_r^rep is what the servo's
// blend (eq. 11) mixes in, through pancomp.
#include "runtime/spec.hpp"

namespace hibre::avoid {

inline const char* const kDefaultScanChannel = "HIBRE/sick/scan";
inline const char* const kDefaultOdometryChannel = "HIBRE/base/odometry";
inline const char* const kNoOdometry = "no_odometry";
inline const char* const kTimeout = "timeout";
inline const char* const kBadScan = "bad_scan";

rt::ModuleSpec make_spec();

}  // namespace hibre::avoid
