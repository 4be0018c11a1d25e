#include "servo/depth_estimate.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "checks/checks.hpp"

namespace hibre::servo {

namespace {
constexpr double kMinSpread = 1e-9;
}

double feature_spread(const Eigen::VectorXd& s) {
  const int n = checks::require_point_features(s, "servo: features for their spread");
  const Eigen::Map<const Eigen::Matrix<double, 2, Eigen::Dynamic>> points(s.data(), 2, n);
  const Eigen::Vector2d centroid = points.rowwise().mean();
  return std::sqrt((points.colwise() - centroid).colwise().squaredNorm().mean());
}

std::optional<Eigen::VectorXd> depth_from_apparent_size(const Eigen::VectorXd& s,
                                                        const Eigen::VectorXd& s_star,
                                                        double z_star) {
  const int n = checks::require_point_features(s, "servo: s");
  checks::require_point_features(s_star, "servo: s_star");
  if (s_star.size() != s.size()) {
    std::ostringstream msg;
    msg << "servo: s has " << s.size() << " entries but s_star has " << s_star.size();
    throw std::invalid_argument(msg.str());
  }
  checks::require_positive(z_star, "servo: z_star");
  const double desired = feature_spread(s_star);
  if (!(desired >= kMinSpread))
    throw std::invalid_argument("servo: the desired points coincide: they define no target size");
  const double current = feature_spread(s);
  if (!(current >= kMinSpread)) return std::nullopt;
  return Eigen::VectorXd::Constant(n, z_star * desired / current);
}

}  // namespace hibre::servo
