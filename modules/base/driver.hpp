#pragma once
// The base driver's logic, a pure core on plain data (times are given, never
// read from a clock): which command drives the motors each period (a
// SetVelocity drive, else the latest input command while it is fresh, else a
// stop), the limits (limiter.hpp), the watchdog, enable/disable, and the
// odometry (odometry.hpp). The module file only decodes, calls and publishes.
//
// Stops. Three ways, on purpose different:
//  - Disable: immediate. The command is zero from that period on, with no ramp
//    (the limiter forgets the last command): the emergency stop.
//  - Stop, the end of a drive, an aborted drive and the watchdog: ramped. The
//    wanted command becomes zero and the limiter brings the wheels down at the
//    acceleration limit along the current arc (no swerve, no wheel slip, so
//    the odometry stays good). From full speed this takes
//    wheel_speed_max / wheel_accel_max seconds (0.6 s for hibre2bis).
//  Stop and Disable also drop the current input command: the base stays
//  stopped until a command newer than the stop comes.
//
// Safety (safety.hpp): whatever the source, the wanted command is capped
// from the latest scan's points before the limits, so that the base brakes
// before a contact; with no scan for scan_timeout_s the layer is inactive.
#include <cstdint>
#include <optional>
#include <string>

#include "base/limiter.hpp"
#include "base/odometry.hpp"
#include "base/safety.hpp"
#include "robot/geometry.hpp"
#include "robot/kinematics.hpp"

namespace hibre::base {

struct EncoderReading {
  double right_wheel_angle = 0, left_wheel_angle = 0;  // rad, accumulated
  double pan_angle = 0;                                // rad
  double right_wheel_speed = 0, left_wheel_speed = 0;  // rad/s, measured
  double pan_rate = 0;                                 // rad/s, measured
};

// SetVelocity: drive at (v, w) and pan at pan_rate for duration_s, then stop.
struct DriveRequest {
  double v = 0, w = 0, pan_rate = 0, duration_s = 0;
};

// Why a drive is refused before it starts.
struct Refusal {
  enum class Kind { Invalid, Disabled, Limit };
  Kind kind;
  std::string message;
};

enum class CommandSource { None, Input, Drive };
const char* to_string(CommandSource s);  // "none", "input", "SetVelocity"

struct PeriodOutput {
  robot::WheelCommand motors;  // after the limits: what the motors get
  CommandSource source = CommandSource::None;
  bool watchdog_tripped = false;  // an input command came, but longer ago than the watchdog
  SafetyVerdict safety;           // what the safety layer did to the wanted command
};

enum class DrivePhase {
  Driving,    // at the requested velocity
  Stopping,   // duration over, ramping down
  Finished,   // at rest after its duration: DONE
  Cancelled,  // ended early (reason: "disabled", "stopped", "replaced")
};
struct DriveStatus {
  DrivePhase phase;
  std::string reason;  // with Cancelled
};

class Driver {
 public:
  // Throws robot::GeometryError or std::invalid_argument (watchdog_s not > 0).
  Driver(const robot::Geometry& g, double watchdog_s);

  // Configuration. A new geometry keeps the pose and the state; the limits
  // become the new robot's physical ones.
  void set_geometry(const robot::Geometry& g);
  void set_limits(const Limits& l);       // std::invalid_argument unless check_within(physical)
  void set_watchdog(double watchdog_s);   // std::invalid_argument unless finite and > 0
  void set_safety(const SafetyConfig& c);  // std::invalid_argument (validate)
  const SafetyConfig& safety() const { return safety_; }
  const robot::Geometry& geometry() const { return geometry_; }
  const Limits& limits() const { return limiter_.limits(); }
  Limits physical_limits() const { return limits_of(geometry_); }

  // Inputs. utime: module time when the command was seen. A reading that is
  // not finite is ignored and returns false.
  bool on_command(const robot::WheelCommand& q, int64_t utime);
  bool on_encoders(const EncoderReading& e);
  // The latest scan's points in B (scan_points), seen at utime.
  void on_scan(std::vector<Eigen::Vector2d> points, int64_t utime);

  // Services.
  void enable();
  void disable();
  void stop();
  void reset_odometry() { odometry_.reset(); }
  bool enabled() const { return enabled_; }

  // Drives (SetVelocity). check_drive says why one would be refused; start_drive
  // requires that it is not, replaces any drive in progress and returns its token.
  std::optional<Refusal> check_drive(const DriveRequest& r) const;
  uint64_t start_drive(const DriveRequest& r);
  DriveStatus drive_status(uint64_t token) const;
  // Forgets a drive. One still in progress (interrupted, aborted) ends like Stop.
  void end_drive(uint64_t token);

  // One period at module time now_utime, for the next dt seconds (at most),
  // since_s after the previous one (the acceleration limit's time; <= 0: dt).
  PeriodOutput period(int64_t now_utime, double dt, double since_s = 0);

  const robot::BasePose& pose() const { return odometry_.pose(); }
  const std::optional<EncoderReading>& encoders() const { return encoders_; }
  const robot::WheelCommand& last_command() const { return limiter_.last(); }
  double watchdog_s() const { return watchdog_s_; }
  const std::vector<Eigen::Vector2d>& scan_points() const { return scan_; }
  int64_t scan_utime() const { return scan_utime_; }

 private:
  struct Drive {
    uint64_t token;
    robot::WheelCommand wheels;
    int64_t duration_us;
    int64_t first_utime = -1;  // first period that drove it
    DrivePhase phase = DrivePhase::Driving;
    std::string reason;
  };
  void cancel_drive(const char* reason);

  robot::Geometry geometry_;
  Limiter limiter_;
  Odometry odometry_;
  double watchdog_s_;
  bool enabled_ = true;
  std::optional<robot::WheelCommand> command_;
  int64_t command_utime_ = 0;
  bool hold_ = false;  // after Stop/Disable: wait for a newer command
  std::optional<EncoderReading> encoders_;
  SafetyConfig safety_;
  std::vector<Eigen::Vector2d> scan_;
  int64_t scan_utime_ = -1;  // < 0: no scan yet
  std::optional<Drive> drive_;
  uint64_t next_token_ = 1;
};

}  // namespace hibre::base
