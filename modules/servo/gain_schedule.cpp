#include "servo/gain_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "checks/checks.hpp"

namespace hibre::servo {

const char* to_string(GainSchedule::Kind kind) {
  switch (kind) {
    case GainSchedule::Kind::constant:
      return "constant";
    case GainSchedule::Kind::linear:
      return "linear";
    case GainSchedule::Kind::exponential:
      return "exponential";
  }
  return "?";
}

GainSchedule GainSchedule::constant(double lambda) {
  checks::require_positive(lambda, "servo: constant gain lambda");
  return GainSchedule(Constant{lambda});
}

GainSchedule GainSchedule::linear(double lambda_zero, double lambda_far, double x_far) {
  checks::require_positive(lambda_zero, "servo: linear gain lambda_zero");
  checks::require_positive(lambda_far, "servo: linear gain lambda_far");
  checks::require_positive(x_far, "servo: linear gain x_far");
  return GainSchedule(Linear{lambda_zero, lambda_far, x_far});
}

GainSchedule GainSchedule::exponential(double beta, double gamma, double delta) {
  checks::require_positive(beta, "servo: exponential gain beta");
  checks::require_positive(gamma, "servo: exponential gain gamma");
  checks::require_positive(delta, "servo: exponential gain delta");
  return GainSchedule(Exponential{beta, gamma, delta});
}

GainSchedule GainSchedule::from_adaptive_gain(double gain_at_zero, double gain_at_infinity,
                                              double slope_at_zero) {
  checks::require_positive(gain_at_infinity, "servo: adaptive gain at infinity");
  checks::require_positive(slope_at_zero, "servo: adaptive gain slope at zero");
  if (!(std::isfinite(gain_at_zero) && gain_at_zero > gain_at_infinity)) {
    std::ostringstream msg;
    msg << "servo: adaptive gain at zero is " << gain_at_zero
        << ", expected a finite gain above the gain at infinity (" << gain_at_infinity
        << ") for eq. 5's beta > 0";
    throw std::invalid_argument(msg.str());
  }
  const double beta = gain_at_zero - gain_at_infinity;
  return exponential(beta, slope_at_zero / beta, gain_at_infinity);
}

double GainSchedule::operator()(double x) const {
  checks::require_positive(x, "servo: gain schedule argument |e|", /*allow_zero=*/true);
  return evaluate(x);
}

double GainSchedule::evaluate(double x) const {
  switch (kind()) {
    case Kind::constant:
      return std::get<Constant>(parameters_).lambda;
    case Kind::linear: {
      const Linear& p = std::get<Linear>(parameters_);
      const double t = std::max(0.0, 1.0 - x / p.x_far);
      return p.lambda_far + (p.lambda_zero - p.lambda_far) * t;
    }
    case Kind::exponential: {
      const Exponential& p = std::get<Exponential>(parameters_);
      return p.beta * std::exp(-p.gamma * x) + p.delta;
    }
  }
  return 0;  // unreachable: the variant has exactly three alternatives
}

std::string GainSchedule::describe() const {
  std::ostringstream out;
  out << to_string(kind()) << "(";
  switch (kind()) {
    case Kind::constant:
      out << "lambda=" << std::get<Constant>(parameters_).lambda;
      break;
    case Kind::linear: {
      const Linear& p = std::get<Linear>(parameters_);
      out << "lambda_zero=" << p.lambda_zero << ", lambda_far=" << p.lambda_far
          << ", x_far=" << p.x_far;
      break;
    }
    case Kind::exponential: {
      const Exponential& p = std::get<Exponential>(parameters_);
      out << "beta=" << p.beta << ", gamma=" << p.gamma << ", delta=" << p.delta;
      break;
    }
  }
  out << ")";
  return out.str();
}

}  // namespace hibre::servo
