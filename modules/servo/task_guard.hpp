#pragma once
// The rules of a GotoObject task around the law (pure: plain data, the time
// given): which inputs are fresh and usable enough to drive the robot, when
// acquisition ends, and the soft start that grows the command from zero.
// The module only converts its messages to these structs and applies the
// verdicts.
#include <cstdint>
#include <string>
#include <vector>

#include "safe_text/safe_text.hpp"

namespace hibre::servo {

// What the servo needs of the tracker's features poster.
struct TrackedPoint {
  double u = 0, v = 0;  // pixels
  bool valid = false;
  std::string status;
};
struct FeaturesSample {
  int64_t utime = 0;    // its header's stamp (module clock)
  int n_points = 0;     // as the tracker declares it
  std::vector<TrackedPoint> points;
  bool valid = false;
  std::string state;    // "tracking" when usable
  std::string reason;   // why not, from the tracker
};
// What it needs of the base's odometry.
struct OdometrySample {
  int64_t utime = 0;
  double pan = 0;
};

// Why the features cannot drive the robot now (null: none came yet), or "".
std::string features_problem(const FeaturesSample* f, int task_points, int64_t now_utime,
                             double max_age_s);
// Why the odometry cannot give the pan angle now, or "".
std::string odometry_problem(const OdometrySample* o, int64_t now_utime, double max_age_s);

// Acquisition: a task waits (with a zero command) for usable features and
// odometry, at most acquire_s; then it fails, naming what was missing.
enum class Acquisition { Servo, Wait, FeaturesLost, NoOdometry };
Acquisition acquire(const std::string& features_problem, const std::string& odometry_problem,
                    double elapsed_s, double acquire_s);

// Soft start: the factor of the law's output since servoing began, from 0 to
// 1 over ramp_s (1 at once when ramp_s is 0), so that the first command is
// not a step from rest.
double soft_start(double since_s, double ramp_s);

// A number as the messages print it (shortest of ostream's default).
inline std::string format(double v) { return safe_text::number(v); }

}  // namespace hibre::servo
