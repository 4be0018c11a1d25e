#pragma once
// The pancomp module ("pancomp", executable hibre-pancomp): q^rep =
// (q_r^rep, q_c^rep) for the servo's blend (repulsive_command.hpp), as its
// own process, as the design card asks. Its declaration is make_spec() in
// pancomp_module.cpp:
//
//   inputs    avoid     hibre.avoid_state_t   HIBRE/avoid/avoid (q_r^rep, active)
//             features  hibre.features_t      HIBRE/tracker/features (s, for L)
//             odometry  hibre.odometry_t      HIBRE/base/odometry (the pan angle, for J)
//             servo     hibre.servo_state_t   HIBRE/servo/servo (Lambda e and the depths,
//                                             while it servoes)
//   posters   qrep      hibre.qrep_t          for every avoid poster
//   params    robot, pan_law (cancel | decoupled | rotation), depth (m, when the servo
//             gives none), max_features_age_s
//   period    25 ms
#include "runtime/spec.hpp"

namespace hibre::pancomp {

inline const char* const kDefaultAvoidChannel = "HIBRE/avoid/avoid";
inline const char* const kDefaultFeaturesChannel = "HIBRE/tracker/features";
inline const char* const kDefaultOdometryChannel = "HIBRE/base/odometry";
inline const char* const kDefaultServoChannel = "HIBRE/servo/servo";

rt::ModuleSpec make_spec();

}  // namespace hibre::pancomp
