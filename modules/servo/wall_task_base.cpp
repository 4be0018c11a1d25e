#include "servo/wall_task_base.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "servo/task_guard.hpp"

namespace hibre::servo {

namespace {
// Odometry kept to find the pose of a frame: longer than a camera period
// and the line poster's age limit.
constexpr int64_t kHistoryUs = 1000000;
}  // namespace

std::string WallTaskCore::start(rt::Context& ctx) {
  try {
    geometry_ = robot::load_robot(io_->s.robot.get());
  } catch (const std::exception& e) {
    return e.what();
  }
  start_utime_ = ctx.now_utime();
  poster_.state = "acquiring";
  poster_.mu = 1;
  return "";
}

double WallTaskCore::elapsed(const rt::Context& ctx) const {
  return static_cast<double>(ctx.now_utime() - start_utime_) * 1e-6;
}

std::string WallTaskCore::read_odometry(const rt::Context& ctx) {
  const hibre::odometry_t* o = io_->s.odometry.latest();
  const OdometrySample sample = o ? OdometrySample{o->header.utime, o->pan} : OdometrySample{};
  std::string problem =
      odometry_problem(o ? &sample : nullptr, ctx.now_utime(), io_->s.max_odometry_age_s.get());
  if (!problem.empty()) return problem;
  if (!std::isfinite(o->x) || !std::isfinite(o->y) || !std::isfinite(o->theta))
    return "the odometry's pose is not finite";
  const Eigen::Vector3d xyt(o->x, o->y, o->theta);
  if (have_pose_ && o->header.utime != pose_.utime) {
    covered_ += (xyt.head<2>() - pose_.xyt.head<2>()).norm();
    turned_ += wrap_angle(xyt.z() - pose_.xyt.z());
  }
  pose_ = {xyt, o->pan, o->header.utime};
  have_pose_ = true;
  if (history_.empty() || history_.back().utime != pose_.utime) history_.push_back(pose_);
  while (history_.size() > 1 && history_.front().utime < pose_.utime - kHistoryUs) history_.pop_front();
  poster_.pan = o->pan;
  poster_.covered_m = covered_;
  return "";
}

const hibre::line_t* WallTaskCore::usable_line(const rt::Context& ctx, const std::string& side) {
  const hibre::line_t* l = io_->line.latest();
  if (l == nullptr) {
    line_problem_ = "no line poster came";
    return nullptr;
  }
  const double age = static_cast<double>(ctx.now_utime() - l->header.utime) * 1e-6;
  poster_.line_age_s = age;
  if (age > io_->max_line_age_s.get()) {
    line_problem_ = "the line poster is " + format(age) + " s old (max_line_age_s " +
                    format(io_->max_line_age_s.get()) + ")";
    return nullptr;
  }
  if (!l->valid) {
    line_problem_ = "the line tracker is " + l->state + (l->reason.empty() ? "" : ": " + l->reason);
    return nullptr;
  }
  if (l->side != side) {
    line_problem_ = "the line tracker follows a wall on the " + l->side + ", the task's is on the " + side;
    return nullptr;
  }
  if (!std::isfinite(l->rho) || !std::isfinite(l->theta) || !(l->px > 0) || !(l->py > 0)) {
    line_problem_ = "the line poster's rho, theta or intrinsics are unusable";
    return nullptr;
  }
  line_problem_.clear();
  return l;
}

Eigen::Vector2d WallTaskCore::normalized(const hibre::line_t& l, double u, double v) {
  return {(u - l.u0) / l.px, (v - l.v0) / l.py};
}

const Pose& WallTaskCore::pose_at(int64_t utime) const {
  if (history_.empty()) return pose_;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it)
    if (it->utime <= utime) return *it;
  return history_.front();
}

std::optional<Eigen::Vector2d> WallTaskCore::corner_of(const hibre::line_t& l) const {
  if (!l.end_visible || !std::isfinite(l.end_u) || !std::isfinite(l.end_v)) return std::nullopt;
  const Pose& at = pose_at(l.frame_utime);
  const Eigen::Vector2d xy = normalized(l, l.end_u, l.end_v);
  const auto p = floor_point_of(geometry_, at.pan, xy.x(), xy.y());
  if (!p) return std::nullopt;
  return at.xyt.head<2>() + Eigen::Rotation2Dd(at.xyt.z()) * *p;
}

std::optional<FloorLine> WallTaskCore::floor_line(const ImageLine& s, int64_t frame_utime) {
  const Pose& at = pose_at(frame_utime);
  auto f = floor_line_of(geometry_, at.pan, s);
  if (!f) return std::nullopt;
  // The direction of travel along it, in the odometry frame.
  if (f->direction.x() < 0) f->direction = -f->direction;
  poster_.wall_angle = -std::atan2(f->direction.y(), f->direction.x());
  poster_.wall_distance_m = f->distance;
  f->direction = Eigen::Rotation2Dd(at.xyt.z()) * f->direction;
  return f;
}

void WallTaskCore::drive(rt::Context& ctx, const Eigen::Vector3d& twist, double task_mu, double ramp) {
  const robot::WheelCommand w = robot::to_wheels(geometry_, {twist(0), twist(1), twist(2)});
  const Eigen::Vector3d q_task(w.q_ri, w.q_le, w.q_pl);
  const hibre::qrep_t* r = io_->s.qrep.latest();
  QrepSample sample;
  if (r != nullptr)
    sample = {r->header.utime, r->active != 0, Eigen::Vector3d(r->q_rep[0], r->q_rep[1], r->q_rep[2]),
              r->nearest_range};
  BlendSettings bs;
  bs.max_age_s = io_->s.max_qrep_age_s.get();
  bs.mu = {io_->s.mu_scale.get(), io_->s.mu_min.get(), io_->s.mu_max.get()};
  bs.proximity_stop = io_->s.proximity_stop.get();
  bs.proximity_free = io_->s.proximity_free.get();
  bs.pan = io_->s.blend_pan.get() == "servo" ? pancomp::PanSource::servo : pancomp::PanSource::compensation;
  const Blended b = blend_with_avoidance(r ? &sample : nullptr, ctx.now_utime(), q_task,
                                         [&] { return std::min(task_mu, bs.mu.mu_max); }, bs);
  hibre::wheel_command_t c{};
  c.q_ri = ramp * b.q(0);
  c.q_le = ramp * b.q(1);
  c.q_pan = ramp * b.q(2);
  io_->s.command.publish(c);
  for (int j = 0; j < 3; ++j) {
    poster_.q_task[j] = q_task(j);
    poster_.q_rep[j] = b.q_rep(j);
  }
  poster_.command[0] = c.q_ri;
  poster_.command[1] = c.q_le;
  poster_.command[2] = c.q_pan;
  poster_.blending = b.blending;
  poster_.mu = b.mu;
  poster_.periods = ++periods_;
  poster_.elapsed_s = elapsed(ctx);
  io_->wall.publish(poster_);
}

rt::Step WallTaskCore::end(rt::Context& ctx, const char* state, rt::Step how, hibre::wall_result_t& out) {
  hibre::wheel_command_t zero{};
  io_->s.command.publish(zero);
  poster_.state = state;
  poster_.message = how.error.message;
  poster_.command[0] = poster_.command[1] = poster_.command[2] = 0;
  poster_.elapsed_s = elapsed(ctx);
  io_->wall.publish(poster_);
  out.covered_m = covered_;
  out.elapsed_s = poster_.elapsed_s;
  out.wall_distance_m = poster_.wall_distance_m;
  out.turned = turned_;
  out.periods = periods_;
  return how;
}

void WallTaskCore::stop(rt::Context& ctx) {
  hibre::wheel_command_t zero{};
  io_->s.command.publish(zero);
  poster_.state = "stopped";
  poster_.message = "interrupted";
  poster_.command[0] = poster_.command[1] = poster_.command[2] = 0;
  poster_.elapsed_s = elapsed(ctx);
  io_->wall.publish(poster_);
}

}  // namespace hibre::servo
