#include "base/driver.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "robot/joint_limits.hpp"
#include "safe_text/safe_text.hpp"

namespace hibre::base {

namespace {

using robot::finite;
using safe_text::number;

void check_watchdog(double s) {
  if (!std::isfinite(s) || !(s > 0))
    throw std::invalid_argument("base: watchdog_s must be finite and > 0, got " + number(s));
}

// Rounding allowance when comparing a request with a limit it was computed at.
constexpr double kLimitSlack = 1e-9;

}  // namespace

const char* to_string(CommandSource s) {
  switch (s) {
    case CommandSource::Input: return "input";
    case CommandSource::Drive: return "SetVelocity";
    case CommandSource::None: break;
  }
  return "none";
}

Driver::Driver(const robot::Geometry& g, double watchdog_s)
    : geometry_(g), limiter_(limits_of(g)), odometry_(g), watchdog_s_(watchdog_s) {
  robot::validate(g);
  check_watchdog(watchdog_s);
}

void Driver::set_geometry(const robot::Geometry& g) {
  robot::validate(g);
  odometry_.set_geometry(g);
  limiter_.set_limits(limits_of(g));
  geometry_ = g;
}

void Driver::set_limits(const Limits& l) {
  const Limits physical = physical_limits();
  if (auto why = check_within(l, physical)) throw std::invalid_argument("base limits: " + *why);
  Limits applied = l;
  applied.pan_min = physical.pan_min;  // the pan's range is the robot's, not settable
  applied.pan_max = physical.pan_max;
  limiter_.set_limits(applied);
}

void Driver::set_watchdog(double watchdog_s) {
  check_watchdog(watchdog_s);
  watchdog_s_ = watchdog_s;
}

bool Driver::on_command(const robot::WheelCommand& q, int64_t utime) {
  if (!finite(q)) return false;
  command_ = q;
  command_utime_ = utime;
  hold_ = false;
  return true;
}

void Driver::set_safety(const SafetyConfig& c) {
  validate(c);
  safety_ = c;
}

void Driver::on_scan(std::vector<Eigen::Vector2d> points, int64_t utime) {
  scan_ = std::move(points);
  scan_utime_ = utime;
}

bool Driver::on_encoders(const EncoderReading& e) {
  const double values[] = {e.right_wheel_angle, e.left_wheel_angle,  e.pan_angle,
                           e.right_wheel_speed, e.left_wheel_speed, e.pan_rate};
  for (double v : values)
    if (!std::isfinite(v)) return false;
  odometry_.update(e.right_wheel_angle, e.left_wheel_angle);
  encoders_ = e;
  return true;
}

void Driver::enable() { enabled_ = true; }

void Driver::disable() {
  enabled_ = false;
  hold_ = true;
  cancel_drive("disabled");
  limiter_.reset();
}

void Driver::stop() {
  hold_ = true;
  cancel_drive("stopped");
}

void Driver::cancel_drive(const char* reason) {
  if (!drive_ || drive_->phase == DrivePhase::Finished || drive_->phase == DrivePhase::Cancelled)
    return;
  drive_->phase = DrivePhase::Cancelled;
  drive_->reason = reason;
}

std::optional<Refusal> Driver::check_drive(const DriveRequest& r) const {
  if (!std::isfinite(r.v) || !std::isfinite(r.w) || !std::isfinite(r.pan_rate) ||
      !std::isfinite(r.duration_s))
    return Refusal{Refusal::Kind::Invalid, "v, w, pan_rate and duration_s must be finite"};
  if (r.duration_s < 0)
    return Refusal{Refusal::Kind::Invalid, "duration_s must be >= 0, got " + number(r.duration_s)};
  if (!enabled_) return Refusal{Refusal::Kind::Disabled, "the base is disabled (call Enable first)"};
  const robot::WheelCommand q = robot::to_wheels(geometry_, {r.v, r.w, r.pan_rate});
  const Limits& l = limiter_.limits();
  const double peak = std::max(std::abs(q.q_ri), std::abs(q.q_le));
  if (peak > l.wheel_speed_max * (1 + kLimitSlack))
    return Refusal{Refusal::Kind::Limit, "v = " + number(r.v) + " m/s, w = " + number(r.w) +
                                             " rad/s needs a wheel at " + number(peak) +
                                             " rad/s, above max_wheel_speed = " +
                                             number(l.wheel_speed_max)};
  if (std::abs(r.pan_rate) > l.pan_rate_max * (1 + kLimitSlack))
    return Refusal{Refusal::Kind::Limit, "pan_rate " + number(r.pan_rate) +
                                             " rad/s is above max_pan_rate = " +
                                             number(l.pan_rate_max)};
  return std::nullopt;
}

uint64_t Driver::start_drive(const DriveRequest& r) {
  if (auto why = check_drive(r)) throw std::invalid_argument("base: drive refused: " + why->message);
  Drive d;
  d.token = next_token_++;
  d.wheels = robot::to_wheels(geometry_, {r.v, r.w, r.pan_rate});
  d.duration_us = std::llround(r.duration_s * 1e6);
  drive_ = d;
  return d.token;
}

DriveStatus Driver::drive_status(uint64_t token) const {
  if (!drive_ || drive_->token != token) return {DrivePhase::Cancelled, "replaced"};
  return {drive_->phase, drive_->reason};
}

void Driver::end_drive(uint64_t token) {
  if (!drive_ || drive_->token != token) return;
  if (drive_->phase == DrivePhase::Driving || drive_->phase == DrivePhase::Stopping) hold_ = true;
  drive_.reset();
}

PeriodOutput Driver::period(int64_t now_utime, double dt, double since_s) {
  PeriodOutput out;
  if (!enabled_) {
    limiter_.reset();
    return out;  // zero, from nobody
  }
  robot::WheelCommand wanted{};
  if (drive_ && (drive_->phase == DrivePhase::Driving || drive_->phase == DrivePhase::Stopping)) {
    out.source = CommandSource::Drive;
    if (drive_->phase == DrivePhase::Driving) {
      if (drive_->first_utime < 0) drive_->first_utime = now_utime;
      // Whole periods: the drive covers the periods that start before its end,
      // half a period of slack absorbing clock jitter.
      const auto dt_us = static_cast<int64_t>(std::llround(dt * 1e6));
      if (now_utime - drive_->first_utime < drive_->duration_us - dt_us / 2)
        wanted = drive_->wheels;
      else
        drive_->phase = DrivePhase::Stopping;
    }
  } else if (command_ && !hold_) {
    const double age_s = static_cast<double>(now_utime - command_utime_) * 1e-6;
    if (command_is_fresh(age_s, watchdog_s_)) {
      wanted = *command_;
      out.source = CommandSource::Input;
    } else {
      out.watchdog_tripped = true;
    }
  }
  const bool scan_fresh =
      scan_utime_ >= 0 && static_cast<double>(now_utime - scan_utime_) * 1e-6 <= safety_.scan_timeout_s;
  if (scan_fresh) {
    const double speed_now = robot::to_twist(geometry_, limiter_.last()).v;
    out.safety = check(geometry_, safety_, scan_, wanted, speed_now, limiter_.limits().wheel_accel_max);
    if (out.safety.scale < 1) {  // only then: a clear path leaves the command bit for bit
      wanted.q_ri *= out.safety.scale;
      wanted.q_le *= out.safety.scale;
    }
  }
  std::optional<double> pan;
  if (encoders_) pan = encoders_->pan_angle;
  out.motors = limiter_.step(wanted, pan, dt, since_s > 0 ? since_s : dt);
  if (drive_ && drive_->phase == DrivePhase::Stopping && limiter_.at_rest())
    drive_->phase = DrivePhase::Finished;
  return out;
}

}  // namespace hibre::base
