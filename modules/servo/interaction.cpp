#include "servo/interaction.hpp"

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include "checks/checks.hpp"

namespace hibre::servo {

const char* to_string(DepthChoice choice) {
  switch (choice) {
    case DepthChoice::current:
      return "current";
    case DepthChoice::desired:
      return "desired";
    case DepthChoice::mean:
      return "mean";
  }
  return "?";
}

DepthChoice depth_choice_from_string(const char* name) {
  for (DepthChoice c : {DepthChoice::current, DepthChoice::desired, DepthChoice::mean}) {
    if (name != nullptr && std::strcmp(name, to_string(c)) == 0) return c;
  }
  throw std::invalid_argument(std::string("servo: unknown depth choice '") +
                              (name ? name : "(null)") + "', expected current, desired or mean");
}

Eigen::Matrix<double, 2, 6> point_interaction(double x, double y, double Z) {
  const double inv_z = 1.0 / Z;
  Eigen::Matrix<double, 2, 6> L;
  L << -inv_z, 0, x * inv_z, x * y, -(1 + x * x), y,  //
      0, -inv_z, y * inv_z, 1 + y * y, -x * y, -x;
  return L;
}

namespace {

// Fills L (already sized 2n x 6) without validation.
void fill_points_interaction(const Eigen::VectorXd& s, const Eigen::VectorXd& Z,
                             InteractionMatrix& L) {
  const Eigen::Index n = Z.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    L.middleRows<2>(2 * i) = point_interaction(s(2 * i), s(2 * i + 1), Z(i));
  }
}

}  // namespace

InteractionMatrix points_interaction(const Eigen::VectorXd& s, const Eigen::VectorXd& Z) {
  const int n = checks::require_point_features(s, "servo: features s");
  checks::require_depths(Z, n, "servo: depths Z");
  InteractionMatrix L(2 * n, 6);
  fill_points_interaction(s, Z, L);
  return L;
}

InteractionMatrix interaction_matrix(DepthChoice choice, const Eigen::VectorXd& s,
                                     const Eigen::VectorXd& Z, const Eigen::VectorXd& s_star,
                                     const Eigen::VectorXd& Z_star) {
  const int n = checks::require_point_features(s, "servo: current features s");
  checks::require_point_features(s_star, "servo: desired features s*");
  if (s_star.size() != s.size()) {
    std::ostringstream msg;
    msg << "servo: desired features s* have size " << s_star.size()
        << ", current features s have size " << s.size() << "; they must match";
    throw std::invalid_argument(msg.str());
  }
  const bool needs_current = choice != DepthChoice::desired;
  const bool needs_desired = choice != DepthChoice::current;
  if (needs_current) checks::require_depths(Z, n, "servo: current depths Z");
  if (needs_desired) checks::require_depths(Z_star, n, "servo: desired depths z*");

  InteractionMatrix L(2 * n, 6);
  switch (choice) {
    case DepthChoice::current:
      fill_points_interaction(s, Z, L);
      break;
    case DepthChoice::desired:
      fill_points_interaction(s_star, Z_star, L);
      break;
    case DepthChoice::mean: {
      InteractionMatrix L_star(2 * n, 6);
      fill_points_interaction(s, Z, L);
      fill_points_interaction(s_star, Z_star, L_star);
      L = 0.5 * (L + L_star);
      break;
    }
  }
  return L;
}

}  // namespace hibre::servo
