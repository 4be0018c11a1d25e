#pragma once
// GotoObject's request (hibre.goto_object_t) as the servo core's plain data:
// desired features in normalized coordinates, the law's options, and the
// task's tolerances. All checks happen here, before anything moves, so that a
// bad request is an ERROR reply naming the field.
#include <string>

#include <Eigen/Core>

#include <hibre/gain_schedule_t.hpp>
#include <hibre/goto_object_t.hpp>

#include "servo/servo_law.hpp"

namespace hibre::servo {

// Pinhole intrinsics: normalized x = (u - u0) / px, y = (v - v0) / py.
struct Intrinsics {
  double px = 600, py = 600, u0 = 320, v0 = 240;
};

struct GotoTask {
  int n_points = 0;
  Eigen::VectorXd s_star;        // normalized (x0, y0, x1, y1, ...)
  Eigen::VectorXd s_star_px;     // the request's pixels, same layout
  Eigen::VectorXd z_star;        // n_points times the request's z*
  ServoOptions options;
  std::string solver_name;       // "pinv" or "svd", as requests name them
  double tolerance_px = 1;
  double timeout_s = 60;
  double ramp_s = 0;
};

// Throws std::invalid_argument naming the field (e.g. "gain_u.beta") and
// saying what is wrong.
GotoTask make_goto_task(const hibre::goto_object_t& request, const Intrinsics& camera);

// One schedule; `field` names it in messages. Throws std::invalid_argument for
// an unknown kind, kind "" (no schedule) or a parameter that is not > 0.
GainSchedule schedule_from(const hibre::gain_schedule_t& g, const std::string& field);

// Pixels (u0, v0, u1, v1, ...) to normalized coordinates and back.
Eigen::VectorXd to_normalized(const Eigen::VectorXd& pixels, const Intrinsics& camera);
Eigen::VectorXd to_pixels(const Eigen::VectorXd& normalized, const Intrinsics& camera);

// max_i |e_i| in pixels: x components times px, y components times py.
double error_max_px(const Eigen::VectorXd& e, const Intrinsics& camera);

}  // namespace hibre::servo
