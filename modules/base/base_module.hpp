#pragma once
// The base module ("base", executable hibre-base): the robot's wheel and pan
// driver. Its declaration (parameters, services, posters, inputs, exceptions,
// period) is make_spec() in base_module.cpp; the logic is the pure core
// driver.hpp (limiter.hpp, odometry.hpp).
//
//   inputs   command   hibre.wheel_command_t  HIBRE/servo/command
//            goal_command hibre.wheel_command_t HIBRE/avoid/command (the newest command drives)
//            encoders  hibre.hw_encoders_t    HIBRE_HW/encoders
//   output   motors    hibre.hw_motors_t      HIBRE_HW/motors, every period
//            scan      hibre.scan_t           HIBRE/sick/scan (the safety layer)
//   poster   odometry  hibre.odometry_t       HIBRE/base/odometry, every period
//            safety    hibre.base_safety_t    HIBRE/base/safety, every period
//   period   10 ms
#include <string>

#include "runtime/bus.hpp"
#include "robot/geometry.hpp"
#include "runtime/spec.hpp"

namespace hibre::base {

inline const char* const kDefaultMotorsChannel = "HIBRE_HW/motors";
inline const char* const kDefaultCommandChannel = "HIBRE/servo/command";
inline const char* const kDefaultGoalCommandChannel = "HIBRE/avoid/command";
inline const char* const kDefaultEncodersChannel = "HIBRE_HW/encoders";
inline const char* const kDefaultScanChannel = "HIBRE/sick/scan";

// Exceptions of the base's services (besides the runtime's).
inline const char* const kDisabled = "disabled";  // SetVelocity while disabled, or ended by Disable
inline const char* const kLimit = "limit";        // SetVelocity beyond the limits
inline const char* const kStopped = "stopped";    // SetVelocity ended early by Stop

rt::ModuleSpec make_spec();

}  // namespace hibre::base
