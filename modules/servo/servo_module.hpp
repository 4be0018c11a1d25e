#pragma once
// The servo module ("servo", executable hibre-servo): the gain-scheduled IBVS
// of the paper's Section II (servo_law.hpp) as a GenoM-style module. Its
// declaration is make_spec() in servo_module.cpp:
//
//   inputs    features  hibre.features_t   HIBRE/tracker/features (the tracker's poster)
//             odometry  hibre.odometry_t   HIBRE/base/odometry (for the pan angle)
//             qrep      hibre.qrep_t       HIBRE/pancomp/qrep: blended by eq. 11 while active
//   posters   command   hibre.wheel_command_t  HIBRE/servo/command (what the base reads):
//                         (q_ri, q_le, q_pan) every period of a GotoObject, then one zero
//             servo     hibre.servo_state_t    HIBRE/servo/servo, every period: e, every
//                         lambda_i, the law's output, the command, the task's options
//   services  GotoObject (activity, hibre.goto_object_t -> hibre.goto_result_t)
//             Stop (activity, empty): a zero command; interrupts GotoObject
//   params    robot (preset or file), px, py, u0, v0, max_features_age_s,
//             max_odometry_age_s, acquire_s, mu_scale, mu_min, mu_max (eq. 12),
//             max_qrep_age_s, blend_pan
//   period    50 ms
//
// GotoObject, every period: s from the latest features (their pixels, with
// the servo's intrinsics), J = robot::camera_jacobian(geometry, pan) at the
// latest odometry's pan angle, q_dot = eq. 4 or eq. 7; DONE with a zero
// command once max_i |e_i| < tolerance_px. Exceptions: features_lost (the
// tracker lost a point, or its features are older than max_features_age_s, or
// none came within acquire_s), no_odometry (likewise for the odometry),
// timeout, singular (L J rank-deficient). Whatever ends it publishes a zero
// command.
#include <string>

#include "robot/geometry.hpp"
#include "runtime/spec.hpp"

namespace hibre::servo {

inline const char* const kFeaturesLost = "features_lost";
inline const char* const kNoOdometry = "no_odometry";
inline const char* const kTimeout = "timeout";
inline const char* const kSingular = "singular";

inline const char* const kDefaultFeaturesChannel = "HIBRE/tracker/features";
inline const char* const kDefaultOdometryChannel = "HIBRE/base/odometry";
inline const char* const kDefaultQrepChannel = "HIBRE/pancomp/qrep";

rt::ModuleSpec make_spec();

}  // namespace hibre::servo
