#include "pancomp/pancomp_module.hpp"

#include <memory>
#include <string>

#include <hibre/avoid_state_t.hpp>
#include <hibre/features_t.hpp>
#include <hibre/nav_goal_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/servo_state_t.hpp>

#include "pancomp/repulsive_command.hpp"
#include "pancomp/target_goal.hpp"
#include "robot/geometry_yaml.hpp"
#include "runtime/context.hpp"
#include "shared/robot_parameter.hpp"

namespace hibre::pancomp {

namespace {

struct State {
  robot::Geometry geometry = robot::load_robot(robot::kDefaultRobot);
  PanLaw law = PanLaw::cancel;
  std::string config_error;
  int64_t computed = 0, refused = 0;
};
State& pancomp(rt::Context& ctx) { return ctx.state<State>(); }

struct Ports {
  rt::Param<std::string> robot, pan_law;
  rt::Param<double> depth, max_features_age_s, pan_gain;
  rt::Poster<hibre::qrep_t> qrep;
  rt::Poster<hibre::nav_goal_t> goal;
  rt::Input<hibre::avoid_state_t> avoid;
  rt::Input<hibre::features_t> features;
  rt::Input<hibre::odometry_t> odometry;
  rt::Input<hibre::servo_state_t> servo;
};

void configure(rt::Context& ctx, const Ports& io) {
  State& st = pancomp(ctx);
  try {
    st.geometry = robot::load_robot(io.robot.get());
    st.law = pan_law_from_string(io.pan_law.get());
    st.config_error.clear();
  } catch (const std::exception& e) {
    st.config_error = e.what();  // the validators passed, the file may have changed: keep the last
  }
}

// The features L is taken at, when they are recent and every point is valid;
// the depths are the servo's while it servoes on the same points, else `depth`.
bool usable_features(const Ports& io, int64_t now, RepulsiveInput& in) {
  const hibre::features_t* f = io.features.latest();
  if (f == nullptr || !f->valid || f->n_points <= 0) return false;
  if (static_cast<double>(now - f->header.utime) * 1e-6 > io.max_features_age_s.get()) return false;
  const int n = f->n_points;
  in.s.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    in.s(2 * i) = f->points[static_cast<size_t>(i)].x;
    in.s(2 * i + 1) = f->points[static_cast<size_t>(i)].y;
  }
  in.depth = Eigen::VectorXd::Constant(n, io.depth.get());
  const hibre::servo_state_t* sv = io.servo.latest();
  if (sv != nullptr && sv->state == "servoing" && sv->n_points == n) {
    for (int i = 0; i < n; ++i) in.depth(i) = sv->depth_used[static_cast<size_t>(i)];
    // The servo's gain schedules are small at a large error (eq. 5), which is
    // when the avoidance has pushed the target off centre: `pan_gain` > 0
    // gives the pan a Lambda of its own, so that it brings the target back
    // while the base goes round an obstacle.
    const double k = io.pan_gain.get();
    in.lambda_e.resize(2 * n);
    for (int i = 0; i < 2 * n; ++i)
      in.lambda_e(i) = (k > 0 ? k : sv->lambdas[static_cast<size_t>(i)]) * sv->e[static_cast<size_t>(i)];
  }
  return true;
}

// The goal view's place for AVOID's goal mode (target_goal.hpp), while the
// servo runs a task (its s* and z* known) and the target is tracked.
void publish_goal(const Ports& io, const State& st, int64_t now) {
  const hibre::features_t* f = io.features.latest();
  const hibre::servo_state_t* sv = io.servo.latest();
  const hibre::odometry_t* odom = io.odometry.latest();
  hibre::nav_goal_t out{};
  RepulsiveInput in;
  if (f != nullptr && sv != nullptr && odom != nullptr && (sv->state == "servoing" || sv->state == "acquiring") &&
      sv->n_points == f->n_points && f->px > 0 && f->py > 0 && usable_features(io, now, in)) {
    Eigen::VectorXd s_star(2 * sv->n_points);
    for (int i = 0; i < sv->n_points; ++i) {
      s_star(2 * i) = (sv->s_star_px[static_cast<size_t>(i)][0] - f->u0) / f->px;
      s_star(2 * i + 1) = (sv->s_star_px[static_cast<size_t>(i)][1] - f->v0) / f->py;
    }
    if (const auto g = target_goal(st.geometry, {odom->x, odom->y, odom->theta}, odom->pan, in.s, s_star, sv->z_star)) {
      out.valid = true;
      out.x = g->goal.x();
      out.y = g->goal.y();
      out.target[0] = g->target.x();
      out.target[1] = g->target.y();
      out.depth = g->depth;
    }
  }
  io.goal.publish(out);
}

void every_period(rt::Context& ctx, const Ports& io) {
  State& st = pancomp(ctx);
  const hibre::avoid_state_t* a = io.avoid.take_new();
  if (a == nullptr) return;
  publish_goal(io, st, ctx.now_utime());
  hibre::qrep_t p{};
  p.avoid_utime = a->header.utime;
  p.active = a->active;
  p.nearest_range = a->has_nearest ? a->nearest_range : 0.0;
  p.pan_law = to_string(st.law);
  p.status = "ok";
  const hibre::odometry_t* odom = io.odometry.latest();
  RepulsiveInput in;
  in.q_r = {a->q_rep[0], a->q_rep[1]};
  in.pan = odom ? odom->pan : 0.0;
  if (odom != nullptr && usable_features(io, ctx.now_utime(), in)) p.features_utime = io.features.latest()->header.utime;
  else in.s.resize(0);
  try {
    const RepulsiveCommand c = repulsive_command(st.geometry, st.law, in);
    for (int j = 0; j < 3; ++j) p.q_rep[j] = c.q(j);
    p.pan_used = to_string(c.used);
    p.status = to_string(c.status);
    p.pan_effect = c.pan_effect;
    p.residual_norm = c.residual_norm;
    ++st.computed;
  } catch (const std::invalid_argument& e) {
    // Inputs the law refuses (a NaN from a faulty sender): q^rep = 0, inactive,
    // and the poster says why.
    p.active = false;
    p.status = std::string("refused: ") + e.what();
    ++st.refused;
  }
  io.qrep.publish(p);
}

}  // namespace

rt::ModuleSpec make_spec() {
  namespace v = rt::validators;
  rt::ModuleSpec spec("pancomp",
                      "pan compensation: q^rep = (AVOID's q_r^rep, the pan rate of eq. 10 or 18) for the "
                      "servo's blend (eq. 11)");
  spec.state(std::make_shared<State>()).period(0.025);
  auto io = std::make_shared<const Ports>(Ports{
      robot::declare_robot_parameter(spec, "robot geometry for the Jacobian (eq. 13-15)"),
      spec.param<std::string>("pan_law", "cancel",
                              "q_c^rep: cancel (eq. 10, e = 0), decoupled (eq. 10 with the servo's Lambda e), "
                              "rotation (eq. 18)",
                              v::one_of({"cancel", "decoupled", "rotation"})),
      spec.param<double>("depth", 1.0, "depth of the points in L when the servo gives none (m)", v::positive()),
      spec.param<double>("max_features_age_s", 0.5, "older features are not used (eq. 18 instead)", v::positive()),
      spec.param<double>("pan_gain", 0.0,
                         "decoupled: Lambda = pan_gain on every component of e (1/s); 0: the servo's Lambda",
                         v::in_range(0, 100)),
      spec.poster<hibre::qrep_t>("qrep", "q^rep = (q_ri, q_le, q_pan) and how q_pan was obtained"),
      spec.poster<hibre::nav_goal_t>("goal", "where C should be for the servo's goal view (AVOID's goal mode)"),
      spec.input<hibre::avoid_state_t>("avoid", kDefaultAvoidChannel, "AVOID's poster (q_r^rep, active)"),
      spec.input<hibre::features_t>("features", kDefaultFeaturesChannel, "the tracker's features"),
      spec.input<hibre::odometry_t>("odometry", kDefaultOdometryChannel, "the base's odometry (the pan angle)"),
      spec.input<hibre::servo_state_t>("servo", kDefaultServoChannel, "the servo's poster (Lambda e, depths)"),
  });
  // One q^rep per AVOID poster, computed when the poster comes (the scan's
  // chain to the motors passes through here on the wall clock).
  spec.trigger(io->avoid);
  spec.on_parameters([io](rt::Context& ctx) { configure(ctx, *io); });
  spec.every_period([io](rt::Context& ctx) { every_period(ctx, *io); });
  return spec;
}

}  // namespace hibre::pancomp
