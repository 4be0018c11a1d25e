#include "pancomp/pancomp_module.hpp"

#include <memory>
#include <string>

#include <hibre/avoid_state_t.hpp>
#include <hibre/features_t.hpp>
#include <hibre/odometry_t.hpp>
#include <hibre/qrep_t.hpp>
#include <hibre/servo_state_t.hpp>

#include "pancomp/repulsive_command.hpp"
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
  rt::Param<double> depth, max_features_age_s;
  rt::Poster<hibre::qrep_t> qrep;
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
    in.lambda_e.resize(2 * n);
    for (int i = 0; i < 2 * n; ++i)
      in.lambda_e(i) = sv->lambdas[static_cast<size_t>(i)] * sv->e[static_cast<size_t>(i)];
  }
  return true;
}

void every_period(rt::Context& ctx, const Ports& io) {
  State& st = pancomp(ctx);
  const hibre::avoid_state_t* a = io.avoid.take_new();
  if (a == nullptr) return;
  hibre::qrep_t p{};
  p.avoid_utime = a->header.utime;
  p.active = a->active;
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
      spec.poster<hibre::qrep_t>("qrep", "q^rep = (q_ri, q_le, q_pan) and how q_pan was obtained"),
      spec.input<hibre::avoid_state_t>("avoid", kDefaultAvoidChannel, "AVOID's poster (q_r^rep, active)"),
      spec.input<hibre::features_t>("features", kDefaultFeaturesChannel, "the tracker's features"),
      spec.input<hibre::odometry_t>("odometry", kDefaultOdometryChannel, "the base's odometry (the pan angle)"),
      spec.input<hibre::servo_state_t>("servo", kDefaultServoChannel, "the servo's poster (Lambda e, depths)"),
  });
  spec.on_parameters([io](rt::Context& ctx) { configure(ctx, *io); });
  spec.every_period([io](rt::Context& ctx) { every_period(ctx, *io); });
  return spec;
}

}  // namespace hibre::pancomp
