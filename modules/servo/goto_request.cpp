#include "servo/goto_request.hpp"

#include <cmath>
#include <stdexcept>

#include "servo/depth_estimate.hpp"

namespace hibre::servo {

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument("GotoObject: " + field + " " + what);
}

void require_positive_field(double v, const std::string& field, bool allow_zero = false) {
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    fail(field, "is " + std::to_string(v) + ", expected a finite number " + (allow_zero ? ">= 0" : "> 0"));
}

}  // namespace

GainSchedule schedule_from(const hibre::gain_schedule_t& g, const std::string& field) {
  try {
    if (g.kind == "constant") return GainSchedule::constant(g.value);
    if (g.kind == "linear") return GainSchedule::linear(g.lambda_zero, g.lambda_far, g.x_far);
    if (g.kind == "exponential") return GainSchedule::exponential(g.beta, g.gamma, g.delta);
  } catch (const std::invalid_argument& e) {
    fail(field, std::string("is not a usable schedule: ") + e.what());
  }
  if (g.kind.empty()) fail(field + ".kind", "is empty: this gain shape needs that schedule");
  fail(field + ".kind", "is '" + g.kind + "', expected constant, linear or exponential");
}

Eigen::VectorXd to_normalized(const Eigen::VectorXd& pixels, const Intrinsics& camera) {
  Eigen::VectorXd s(pixels.size());
  for (Eigen::Index i = 0; i + 1 < pixels.size(); i += 2) {
    s(i) = (pixels(i) - camera.u0) / camera.px;
    s(i + 1) = (pixels(i + 1) - camera.v0) / camera.py;
  }
  return s;
}

Eigen::VectorXd to_pixels(const Eigen::VectorXd& normalized, const Intrinsics& camera) {
  Eigen::VectorXd p(normalized.size());
  for (Eigen::Index i = 0; i + 1 < normalized.size(); i += 2) {
    p(i) = camera.u0 + camera.px * normalized(i);
    p(i + 1) = camera.v0 + camera.py * normalized(i + 1);
  }
  return p;
}

double error_max_px(const Eigen::VectorXd& e, const Intrinsics& camera) {
  double m = 0;
  for (Eigen::Index i = 0; i < e.size(); ++i)
    m = std::max(m, std::abs(e(i)) * (i % 2 == 0 ? camera.px : camera.py));
  return m;
}

GotoTask make_goto_task(const hibre::goto_object_t& r, const Intrinsics& camera) {
  GotoTask t;
  if (r.n_points < 2 || static_cast<size_t>(r.n_points) != r.s_star_px.size())
    fail("s_star_px", "has " + std::to_string(r.n_points) +
                          " points, expected at least 2 (the robot has 3 joints to drive)");
  t.n_points = r.n_points;
  t.s_star_px.resize(2 * t.n_points);
  for (int i = 0; i < t.n_points; ++i) {
    for (int c = 0; c < 2; ++c) {
      const double v = r.s_star_px[static_cast<size_t>(i)][static_cast<size_t>(c)];
      if (!std::isfinite(v))
        fail("s_star_px[" + std::to_string(i) + "][" + std::to_string(c) + "]", "is not finite");
      t.s_star_px(2 * i + c) = v;
    }
  }
  t.s_star = to_normalized(t.s_star_px, camera);
  if (feature_spread(t.s_star) < 1e-6)
    fail("s_star_px", "has all its points at one place: they define no target");
  require_positive_field(r.z_star, "z_star");
  t.z_star = Eigen::VectorXd::Constant(t.n_points, r.z_star);

  ServoOptions& o = t.options;
  if (r.depth.empty() || r.depth == "desired") {
    o.depth = DepthChoice::desired;
  } else if (r.depth == "current") {
    o.depth = DepthChoice::current;
  } else if (r.depth == "mean") {
    o.depth = DepthChoice::mean;
  } else {
    fail("depth", "is '" + r.depth + "', expected current, desired or mean");
  }
  if (r.solver.empty() || r.solver == "svd") {
    o.solver = Solver::svd;
    t.solver_name = "svd";
  } else if (r.solver == "pinv") {
    o.solver = Solver::pseudo_inverse;
    t.solver_name = "pinv";
  } else {
    fail("solver", "is '" + r.solver + "', expected pinv or svd");
  }
  if (r.scalar_argument.empty() || r.scalar_argument == "error_max") {
    o.gain.scalar_argument = ScalarGainArgument::error_max;
  } else if (r.scalar_argument == "joint_velocity_max") {
    o.gain.scalar_argument = ScalarGainArgument::joint_velocity_max;
  } else {
    fail("scalar_argument", "is '" + r.scalar_argument + "', expected error_max or joint_velocity_max");
  }
  // The schedules the shape does not use must be left empty, so that a
  // request never silently ignores gains its author meant to apply.
  auto unused = [](const hibre::gain_schedule_t& g, const std::string& field, const std::string& shape) {
    if (!g.kind.empty()) fail(field + ".kind", "is '" + g.kind + "' but a " + shape + " gain does not use it");
  };
  if (r.gain_shape == "scalar") {
    o.gain.shape = GainShape::scalar;
    o.gain.scalar = schedule_from(r.gain, "gain");
    unused(r.gain_u, "gain_u", "scalar");
    unused(r.gain_v, "gain_v", "scalar");
  } else if (r.gain_shape == "diagonal") {
    o.gain.shape = GainShape::diagonal;
    o.gain.u = schedule_from(r.gain_u, "gain_u");
    o.gain.v = schedule_from(r.gain_v, "gain_v");
    unused(r.gain, "gain", "diagonal");
    if (!r.scalar_argument.empty()) fail("scalar_argument", "is set but a diagonal gain does not use it");
  } else {
    fail("gain_shape", "is '" + r.gain_shape + "', expected scalar or diagonal");
  }
  require_positive_field(r.tolerance_px, "tolerance_px");
  require_positive_field(r.timeout_s, "timeout_s");
  require_positive_field(r.ramp_s, "ramp_s", /*allow_zero=*/true);
  t.tolerance_px = r.tolerance_px;
  t.timeout_s = r.timeout_s;
  t.ramp_s = r.ramp_s;
  validate(o);
  return t;
}

}  // namespace hibre::servo
