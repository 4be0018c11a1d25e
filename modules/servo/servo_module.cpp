#include "servo/servo_module.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include <hibre/empty_t.hpp>
#include <hibre/features_t.hpp>
#include <hibre/goto_object_t.hpp>
#include <hibre/goto_result_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/servo_state_t.hpp>
#include <hibre/wheel_command_t.hpp>

#include "pancomp/mu_blend.hpp"
#include "pancomp/pan_compensation.hpp"
#include "runtime/context.hpp"
#include "runtime/one_step.hpp"
#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"
#include "shared/robot_parameter.hpp"
#include "servo/depth_estimate.hpp"
#include "servo/goto_request.hpp"
#include "servo/interaction.hpp"
#include "servo/qrep_blend.hpp"
#include "servo/task_guard.hpp"
#include "servo/wall_tasks.hpp"

namespace hibre::servo {

namespace {

struct State {
  const void* owner = nullptr;     // the GotoObject that publishes the posters, if one runs
  hibre::servo_state_t poster{};   // the latest content, republished while idle
};
State& shared(rt::Context& ctx) { return ctx.state<State>(); }

// The handles of what make_spec() declares.
struct Ports {
  rt::Param<std::string> robot;
  rt::Param<double> px, py, u0, v0;
  rt::Param<double> max_features_age_s, max_odometry_age_s, acquire_s;
  rt::Param<double> mu_scale, mu_min, mu_max, max_qrep_age_s, proximity_stop, proximity_free;
  rt::Param<std::string> blend_pan;
  rt::Poster<hibre::wheel_command_t> command;
  rt::Poster<hibre::servo_state_t> servo;
  rt::Input<hibre::features_t> features;
  rt::Input<hibre::odometry_t> odometry;
  rt::Input<hibre::qrep_t> qrep;
};
using IO = std::shared_ptr<const Ports>;

void publish_command(const Ports& io, double q_ri, double q_le, double q_pan) {
  hibre::wheel_command_t c{};
  c.q_ri = q_ri;
  c.q_le = q_le;
  c.q_pan = q_pan;
  io.command.publish(c);
}

std::string describe_or_empty(const GainSchedule& s, bool used) { return used ? s.describe() : ""; }

const char* depth_name(DepthChoice d) { return to_string(d); }

// The messages as the task's rules (task_guard.hpp) see them.
std::optional<FeaturesSample> sample(const hibre::features_t* f) {
  if (f == nullptr) return std::nullopt;
  FeaturesSample s;
  s.utime = f->header.utime;
  s.n_points = f->n_points;
  s.valid = f->valid;
  s.state = f->state;
  s.reason = f->reason;
  for (const auto& p : f->points) s.points.push_back({p.u, p.v, p.valid != 0, p.status});
  return s;
}
std::optional<OdometrySample> sample(const hibre::odometry_t* o) {
  if (o == nullptr) return std::nullopt;
  return OdometrySample{o->header.utime, o->pan};
}
template <class T>
const T* get(const std::optional<T>& o) {
  return o ? &*o : nullptr;
}

class GotoObject : public rt::Activity<hibre::goto_object_t, hibre::goto_result_t> {
 public:
  explicit GotoObject(IO io) : io_(std::move(io)) {}
  rt::Outcome start(rt::Context& ctx) override {
    camera_ = {io_->px.get(), io_->py.get(), io_->u0.get(), io_->v0.get()};
    try {
      geometry_ = robot::load_robot(io_->robot.get());
      task_ = make_goto_task(input, camera_);
    } catch (const std::exception& e) {
      return rt::Outcome::Error(rt::exc::kInvalidArgument, e.what());
    }
    start_utime_ = ctx.now_utime();
    fill_options();
    shared(ctx).owner = this;
    return rt::Outcome::Ok();
  }

  rt::Step step(rt::Context& ctx) override {
    const double elapsed = static_cast<double>(ctx.now_utime() - start_utime_) * 1e-6;
    poster_.elapsed_s = elapsed;
    if (elapsed >= task_.timeout_s)
      return end(ctx, "failed", rt::Step::Fail(kTimeout, "not at the goal after " + format(task_.timeout_s) +
                                                             " s: max |e| = " + format(poster_.error_max_px) +
                                                             " px, tolerance " + format(task_.tolerance_px) + " px"));
    const hibre::features_t* features = io_->features.latest();
    const hibre::odometry_t* odometry = io_->odometry.latest();
    const std::string features_problem = servo::features_problem(
        get(sample(features)), task_.n_points, ctx.now_utime(), io_->max_features_age_s.get());
    const std::string odometry_problem = servo::odometry_problem(
        get(sample(odometry)), ctx.now_utime(), io_->max_odometry_age_s.get());
    if (!servoing_) {
      switch (acquire(features_problem, odometry_problem, elapsed, io_->acquire_s.get())) {
        case Acquisition::Servo:
          servoing_ = true;
          servo_start_utime_ = ctx.now_utime();
          blended_once_ = false;
          break;
        case Acquisition::NoOdometry: return end(ctx, "failed", rt::Step::Fail(kNoOdometry, odometry_problem));
        case Acquisition::FeaturesLost: return end(ctx, "failed", rt::Step::Fail(kFeaturesLost, features_problem));
        case Acquisition::Wait:
          poster_.state = "acquiring";
          publish_command(*io_, 0, 0, 0);
          io_->servo.publish(poster_);
          return rt::Step::Continue();
      }
    }
    if (!features_problem.empty()) return end(ctx, "failed", rt::Step::Fail(kFeaturesLost, features_problem));
    if (!odometry_problem.empty()) return end(ctx, "failed", rt::Step::Fail(kNoOdometry, odometry_problem));
    return control(ctx, *features, *odometry);
  }

  void stop(rt::Context& ctx) override {
    publish_command(*io_, 0, 0, 0);
    if (shared(ctx).owner != this) return;  // a newer GotoObject took over
    poster_.state = "stopped";
    poster_.message = "interrupted";
    poster_.command[0] = poster_.command[1] = poster_.command[2] = 0;
    io_->servo.publish(poster_);
    shared(ctx).poster = poster_;
    shared(ctx).owner = nullptr;
  }

  std::string state() const override { return servoing_ ? "servoing" : "acquiring"; }

 private:
  void fill_options() {
    const ServoOptions& o = task_.options;
    const bool scalar = o.gain.shape == GainShape::scalar;
    poster_.state = "acquiring";
    poster_.mu = 1;
    poster_.depth = depth_name(o.depth);
    poster_.solver = task_.solver_name;
    poster_.gain_shape = to_string(o.gain.shape);
    poster_.scalar_argument = scalar ? to_string(o.gain.scalar_argument) : "";
    poster_.gain = describe_or_empty(o.gain.scalar, scalar);
    poster_.gain_u = describe_or_empty(o.gain.u, !scalar);
    poster_.gain_v = describe_or_empty(o.gain.v, !scalar);
    poster_.z_star = task_.z_star(0);
    poster_.tolerance_px = task_.tolerance_px;
    poster_.ramp_s = task_.ramp_s;
    const int n = task_.n_points;
    poster_.n_points = static_cast<int16_t>(n);
    poster_.n_features = static_cast<int16_t>(2 * n);
    poster_.s_px.assign(static_cast<size_t>(n), std::vector<double>(2, 0.0));
    poster_.s_star_px.assign(static_cast<size_t>(n), std::vector<double>(2, 0.0));
    for (int i = 0; i < n; ++i) {
      poster_.s_star_px[static_cast<size_t>(i)] = {task_.s_star_px(2 * i), task_.s_star_px(2 * i + 1)};
    }
    poster_.depth_used.assign(static_cast<size_t>(n), 0.0);
    poster_.e.assign(static_cast<size_t>(2 * n), 0.0);
    poster_.lambdas.assign(static_cast<size_t>(2 * n), 0.0);
  }

  rt::Step control(rt::Context& ctx, const hibre::features_t& f, const hibre::odometry_t& odometry) {
    const int n = task_.n_points;
    Eigen::VectorXd s_px(2 * n);
    for (int i = 0; i < n; ++i) {
      s_px(2 * i) = f.points[static_cast<size_t>(i)].u;
      s_px(2 * i + 1) = f.points[static_cast<size_t>(i)].v;
    }
    ServoInput in;
    in.s = to_normalized(s_px, camera_);
    in.s_star = task_.s_star;
    in.depth_star = task_.z_star;
    in.depth = task_.z_star;
    if (task_.options.depth != DepthChoice::desired) {
      const std::optional<Eigen::VectorXd> z = depth_from_apparent_size(in.s, task_.s_star, task_.z_star(0));
      if (!z)
        return end(ctx, "failed",
                   rt::Step::Fail(kSingular, "the current points coincide: their depth cannot be estimated"));
      in.depth = *z;
    }
    in.jacobian = robot::camera_jacobian(geometry_, odometry.pan);
    ServoOutput out;
    try {
      out = compute_servo_law(in, task_.options);
    } catch (const std::invalid_argument& e) {
      return end(ctx, "failed", rt::Step::Fail(kFeaturesLost, std::string("unusable features: ") + e.what()));
    }
    ++periods_;
    if (f.frame_utime != last_frame_utime_) {
      ++frames_;
      last_frame_utime_ = f.frame_utime;
    }
    poster_.features_utime = f.header.utime;
    poster_.frame_utime = f.frame_utime;
    poster_.features_age_s = static_cast<double>(ctx.now_utime() - f.header.utime) * 1e-6;
    poster_.pan = odometry.pan;
    for (int i = 0; i < n; ++i) {
      poster_.s_px[static_cast<size_t>(i)] = {s_px(2 * i), s_px(2 * i + 1)};
      poster_.depth_used[static_cast<size_t>(i)] = in.depth(i);
    }
    for (int i = 0; i < 2 * n; ++i) {
      poster_.e[static_cast<size_t>(i)] = out.error(i);
      poster_.lambdas[static_cast<size_t>(i)] = out.lambda(i);
    }
    poster_.error_max_px = error_max_px(out.error, camera_);
    poster_.inverse_condition = out.inverse_condition;
    poster_.periods = periods_;
    for (int j = 0; j < 3; ++j) poster_.q_dot[j] = out.q_dot.size() > j ? out.q_dot(j) : 0.0;
    const Eigen::Vector3d q = blended(ctx, in, Eigen::Vector3d(poster_.q_dot[0], poster_.q_dot[1], poster_.q_dot[2]));
    if (out.status == ServoStatus::singular)
      return end(ctx, "failed",
                 rt::Step::Fail(kSingular, "L J is singular: sigma_min / sigma_max = " +
                                               format(out.inverse_condition)));
    if (poster_.error_max_px < task_.tolerance_px) {
      output.error_max_px = poster_.error_max_px;
      output.elapsed_s = poster_.elapsed_s;
      output.periods = periods_;
      output.frames = frames_;
      return end(ctx, "done", rt::Step::Done());
    }
    // Soft start: the command grows from zero over ramp_s, so that the first
    // one is not a step from rest.
    const double since = static_cast<double>(ctx.now_utime() - servo_start_utime_) * 1e-6;
    const double scale = soft_start(since, task_.ramp_s);
    for (int j = 0; j < 3; ++j) poster_.command[j] = scale * q(j);
    poster_.state = "servoing";
    publish_command(*io_, poster_.command[0], poster_.command[1], poster_.command[2]);
    io_->servo.publish(poster_);
    return rt::Step::Continue();
  }

  // Eq. 11: q = mu q_vs + (1 - mu) q^rep while pancomp's q^rep is recent and
  // AVOID active, mu from the centroid's error (eq. 12); else the pure servo.
  Eigen::Vector3d blended(rt::Context& ctx, const ServoInput& in, const Eigen::Vector3d& q_vs) {
    for (int j = 0; j < 3; ++j) poster_.q_vs[j] = q_vs(j);
    const hibre::qrep_t* r = io_->qrep.latest();
    QrepSample sample;
    if (r != nullptr)
      sample = {r->header.utime, r->active != 0, Eigen::Vector3d(r->q_rep[0], r->q_rep[1], r->q_rep[2]),
                r->nearest_range};
    BlendSettings bs;
    bs.max_age_s = io_->max_qrep_age_s.get();
    bs.mu = {io_->mu_scale.get(), io_->mu_min.get(), io_->mu_max.get()};
    bs.proximity_stop = io_->proximity_stop.get();
    bs.proximity_free = io_->proximity_free.get();
    bs.pan = io_->blend_pan.get() == "servo" ? pancomp::PanSource::servo : pancomp::PanSource::compensation;
    const Blended b = blend_with_avoidance(r ? &sample : nullptr, ctx.now_utime(), q_vs,
                                           [&] { return pancomp::blend_weight(in.s, in.s_star, bs.mu); }, bs);
    poster_.blending = b.blending;
    poster_.mu = b.mu;
    for (int j = 0; j < 3; ++j) poster_.q_rep[j] = b.q_rep(j);
    Eigen::VectorXd q = b.q;
    // The pan for the wheel speeds the base really makes (measured), not
    // the blend's: its limits make the wheels lag or fall short of q while
    // the pan follows at once (pancomp/pan_compensation.hpp). Also after a
    // blend, while AVOID runs (a recent q^rep, inactive): where the blend
    // ends, q_vs may ask the base, going straight, for a fast turn that its
    // acceleration limit delays, and a pan that turned at once for it swept
    // the target 55 px in a frame (fig13 on nav_fig13_moved: features lost).
    // Before the first blend the pure servo is eq. 7's, as in fig02-05.
    if (b.blending) blended_once_ = true;
    const bool avoiding = blended_once_ && r != nullptr &&
                          static_cast<double>(ctx.now_utime() - r->header.utime) * 1e-6 <= bs.max_age_s;
    if (const hibre::odometry_t* o = io_->odometry.latest();
        (b.blending || avoiding) && o != nullptr && bs.pan == pancomp::PanSource::compensation)
      q(2) = pancomp::pan_for_real_motion(points_interaction(in.s, in.depth), in.jacobian, q,
                                          Eigen::Vector2d(o->q_ri, o->q_le));
    return q;
  }

  // Ends the task: a zero command, the final poster, and the module idle.
  rt::Step end(rt::Context& ctx, const char* state, rt::Step how) {
    publish_command(*io_, 0, 0, 0);
    poster_.state = state;
    poster_.message = how.error.message;
    poster_.command[0] = poster_.command[1] = poster_.command[2] = 0;
    io_->servo.publish(poster_);
    shared(ctx).poster = poster_;
    if (shared(ctx).owner == this) shared(ctx).owner = nullptr;
    return how;
  }

  IO io_;
  Intrinsics camera_;
  robot::Geometry geometry_;
  GotoTask task_;
  hibre::servo_state_t poster_{};
  int64_t start_utime_ = 0;
  int64_t servo_start_utime_ = 0;
  bool blended_once_ = false;  // a q^rep was blended in this task: the pan follows the real wheels from then on
  bool servoing_ = false;
  int64_t periods_ = 0;
  int64_t frames_ = 0;
  int64_t last_frame_utime_ = -1;
};

}  // namespace

rt::ModuleSpec make_spec() {
  namespace v = rt::validators;
  auto st = std::make_shared<State>();
  st->poster.state = "idle";
  st->poster.mu = 1;
  rt::ModuleSpec spec("servo", "gain-scheduled image-based visual servoing on point features (paper, Section II)");
  spec.state(st).period(0.05);
  const IO io = std::make_shared<const Ports>(Ports{
      robot::declare_robot_parameter(
          spec, "robot geometry for the Jacobian (eq. 13-15): a preset (libs/robot/presets) or a file"),
      spec.param<double>("px", 600.0, "focal length in pixels, x (normalizes s and s*)", v::positive()),
      spec.param<double>("py", 600.0, "focal length in pixels, y", v::positive()),
      spec.param<double>("u0", 320.0, "principal point u (px)", v::in_range(0, 16384)),
      spec.param<double>("v0", 240.0, "principal point v (px)", v::in_range(0, 16384)),
      spec.param<double>("max_features_age_s", 0.5, "features older than this are lost (features_lost)",
                         v::positive()),
      spec.param<double>("max_odometry_age_s", 0.5, "odometry older than this is lost (no_odometry)",
                         v::positive()),
      spec.param<double>("acquire_s", 1.0,
                         "GotoObject waits this long for valid features and odometry before failing",
                         v::positive()),
      spec.param<double>("mu_scale", 0.1, "eq. 12: the centroid error (normalized) at which mu = 0.63",
                         v::positive()),
      spec.param<double>("mu_min", 0.05, "eq. 12: the smallest mu (0 < mu_min <= mu_max < 1)",
                         v::in_range(1e-6, 1 - 1e-6)),
      spec.param<double>("mu_max", 0.95, "eq. 12: the largest mu", v::in_range(1e-6, 1 - 1e-6)),
      spec.param<double>("max_qrep_age_s", 0.2, "an older q^rep is not blended (the pure servo)", v::positive()),
      spec.param<double>("proximity_stop", 0.1, "clearance (m) at which mu is bounded to mu_min", v::in_range(0, 10)),
      spec.param<double>("proximity_free", 0.4, "clearance (m) from which proximity does not bound mu",
                         v::in_range(0, 10)),
      spec.param<std::string>("blend_pan", "compensation",
                              "eq. 11 on the pan too (compensation) or the servo's pan only (servo)",
                              v::one_of({"compensation", "servo"})),
      spec.poster<hibre::wheel_command_t>("command",
                                          "joint velocities (q_ri, q_le, q_pan) for the base, every period of a task"),
      spec.poster<hibre::servo_state_t>("servo", "e, every lambda_i, the law's output, the command and the options"),
      spec.input<hibre::features_t>("features", kDefaultFeaturesChannel, "the tracker's features poster"),
      spec.input<hibre::odometry_t>("odometry", kDefaultOdometryChannel, "the base's odometry (its pan angle)"),
      spec.input<hibre::qrep_t>("qrep", kDefaultQrepChannel, "pancomp's q^rep, blended by eq. 11 while active"),
  });
  spec.exception(kFeaturesLost, "the tracker lost the target (or its features stopped coming)")
      .exception(kNoOdometry, "no recent odometry: the pan angle is unknown")
      .exception(kTimeout, "the goal was not reached within the task's timeout_s")
      .exception(kSingular, "L J is rank-deficient: no command");
  spec.activity<GotoObject>("GotoObject",
                            "bring the tracked points to s* (goto_object_t); DONE below tolerance_px",
                            [io] { return std::make_unique<GotoObject>(io); })
      .interrupts(servo_tasks_but("GotoObject"))
      .raises({kFeaturesLost, kNoOdometry, kTimeout, kSingular});
  declare_wall_tasks(spec, {io->robot, io->max_odometry_age_s, io->acquire_s, io->mu_scale, io->mu_min, io->mu_max,
                            io->max_qrep_age_s, io->proximity_stop, io->proximity_free, io->blend_pan, io->command,
                            io->odometry, io->qrep});
  spec.activity<rt::OneStep>("Stop", "a zero command; interrupts every task", [io] {
        return std::make_unique<rt::OneStep>("stopping", [io](rt::Context&) { publish_command(*io, 0, 0, 0); });
      })
      .interrupts(servo_tasks_but("Stop"));
  // On the wall clock, new features (the tracker's answer to a frame) and a
  // new q^rep (pancomp's to a scan) run the task at once, so that a frame or
  // the blend reaches the base within its chain instead of at the next 50 ms
  // period (the law needs no step length: a step refreshes the command).
  spec.trigger(io->features).trigger(io->qrep);
  spec.every_period([io](rt::Context& ctx) {
    State& s = shared(ctx);
    if (s.owner == nullptr) io->servo.publish(s.poster);
  });
  return spec;
}

}  // namespace hibre::servo
