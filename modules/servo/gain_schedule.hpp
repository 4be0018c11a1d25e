#pragma once
// Gain schedules of the paper's Section II.B: the gain lambda as a function of
// an error magnitude x >= 0. x is an error in normalized image coordinates
// (dimensionless: pixels divided by the focal length), either |e|_max for a
// scalar gain (eq. 4-5) or |e_i| for the entry lambda_i of a diagonal gain
// (eq. 6-7). Every schedule is > 0 for all x.
//
//  constant:     lambda(x) = lambda
//  linear:       lambda(x) = lambda_far + (lambda_zero - lambda_far) * max(0, 1 - x / x_far)
//                i.e. a straight line from lambda_zero at x = 0 to lambda_far at
//                x = x_far, then flat. The paper only names a linear schedule and
//                refers to [33]; this form is ours, chosen so that, like eq. 5,
//                the gain is small for a large error and large near the goal when
//                lambda_zero > lambda_far (either order is accepted).
//  exponential:  lambda(x) = beta * exp(-gamma * x) + delta, beta, gamma, delta > 0 (eq. 5)
//
// Eq. 5 is ViSP's vpAdaptiveGain, lambda(x) = (l0 - linf) exp(-l0' x / (l0 - linf)) + linf,
// with l0 = lambda(0) = beta + delta, linf = lambda(inf) = delta and l0' = beta * gamma
// (the magnitude of the slope at 0); conversely beta = l0 - linf, gamma = l0' / (l0 - linf),
// delta = linf. `from_adaptive_gain` does that mapping.
#include <string>
#include <variant>

namespace hibre::servo {

class GainSchedule {
 public:
  enum class Kind { constant, linear, exponential };
  struct Constant {
    double lambda;
  };
  struct Linear {
    double lambda_zero;  // gain at x = 0
    double lambda_far;   // gain for x >= x_far
    double x_far;        // error at which the line reaches lambda_far
  };
  struct Exponential {
    double beta, gamma, delta;  // eq. 5
  };
  using Parameters = std::variant<Constant, Linear, Exponential>;

  // Each factory throws std::invalid_argument (naming the parameter) unless
  // every parameter is finite and > 0.
  static GainSchedule constant(double lambda);
  static GainSchedule linear(double lambda_zero, double lambda_far, double x_far);
  static GainSchedule exponential(double beta, double gamma, double delta);
  // vpAdaptiveGain(gain_at_zero, gain_at_infinity, slope_at_zero) as eq. 5;
  // needs gain_at_zero > gain_at_infinity > 0 and slope_at_zero > 0.
  static GainSchedule from_adaptive_gain(double gain_at_zero, double gain_at_infinity,
                                         double slope_at_zero);

  // lambda(x); throws std::invalid_argument unless x is finite and >= 0.
  double operator()(double x) const;
  // lambda(x) without the check, for callers that have validated x.
  double evaluate(double x) const;

  Kind kind() const { return static_cast<Kind>(parameters_.index()); }
  const Parameters& parameters() const { return parameters_; }
  // e.g. "exponential(beta=4, gamma=10, delta=0.4)", for logs and posters.
  std::string describe() const;

 private:
  explicit GainSchedule(Parameters p) : parameters_(p) {}
  Parameters parameters_;
};

const char* to_string(GainSchedule::Kind kind);

}  // namespace hibre::servo
