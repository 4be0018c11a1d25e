#include "servo/task_guard.hpp"

#include <algorithm>
#include <cmath>

namespace hibre::servo {

namespace {
double age_s(int64_t now_utime, int64_t stamp_utime) {
  return static_cast<double>(now_utime - stamp_utime) * 1e-6;
}
}  // namespace

std::string features_problem(const FeaturesSample* f, int task_points, int64_t now_utime,
                             double max_age_s) {
  if (f == nullptr) return "no features from the tracker";
  const double age = age_s(now_utime, f->utime);
  if (age > max_age_s) return "the latest features are " + format(age) + " s old";
  if (f->n_points != task_points || f->points.size() != static_cast<size_t>(task_points))
    return "the tracker gives " + std::to_string(f->n_points) + " points, the task has " +
           std::to_string(task_points) + " (tracker state " + f->state + ")";
  if (!f->valid || f->state != "tracking")
    return "tracker state " + f->state + (f->reason.empty() ? "" : ": " + f->reason);
  for (size_t i = 0; i < f->points.size(); ++i) {
    const TrackedPoint& p = f->points[i];
    if (!p.valid || !std::isfinite(p.u) || !std::isfinite(p.v))
      return "point " + std::to_string(i) + " is not valid (" + p.status + ")";
  }
  return "";
}

std::string odometry_problem(const OdometrySample* o, int64_t now_utime, double max_age_s) {
  if (o == nullptr) return "no odometry from the base";
  const double age = age_s(now_utime, o->utime);
  if (age > max_age_s) return "the latest odometry is " + format(age) + " s old";
  if (!std::isfinite(o->pan)) return "the odometry's pan angle is not finite";
  return "";
}

Acquisition acquire(const std::string& features_problem, const std::string& odometry_problem,
                    double elapsed_s, double acquire_s) {
  if (features_problem.empty() && odometry_problem.empty()) return Acquisition::Servo;
  if (elapsed_s < acquire_s) return Acquisition::Wait;
  // Both missing: the features are named, as the task cannot even start.
  return features_problem.empty() ? Acquisition::NoOdometry : Acquisition::FeaturesLost;
}

double soft_start(double since_s, double ramp_s) {
  return ramp_s > 0 ? std::min(1.0, since_s / ramp_s) : 1.0;
}

}  // namespace hibre::servo
