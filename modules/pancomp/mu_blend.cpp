#include "pancomp/mu_blend.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "checks/checks.hpp"

namespace hibre::pancomp {

void validate(const MuParameters& p) {
  checks::require_positive(p.scale, "pancomp: mu scale");
  const bool ok = std::isfinite(p.mu_min) && std::isfinite(p.mu_max) && p.mu_min > 0 &&
                  p.mu_min <= p.mu_max && p.mu_max < 1;
  if (!ok) {
    std::ostringstream msg;
    msg << "pancomp: mu limits [" << p.mu_min << ", " << p.mu_max
        << "] must satisfy 0 < mu_min <= mu_max < 1";
    throw std::invalid_argument(msg.str());
  }
}

Eigen::Vector2d feature_centroid(const Eigen::VectorXd& s) {
  const int n = checks::require_point_features(s, "pancomp: features");
  return Eigen::Map<const Eigen::Matrix2Xd>(s.data(), 2, n).rowwise().mean();
}

double blend_weight(double centroid_error, const MuParameters& p) {
  validate(p);
  checks::require_positive(centroid_error, "pancomp: centroid error", /*allow_zero=*/true);
  const double mu = 1 - std::exp(-centroid_error / p.scale);
  return std::clamp(mu, p.mu_min, p.mu_max);
}

double blend_weight(const Eigen::VectorXd& s, const Eigen::VectorXd& s_star,
                    const MuParameters& p) {
  if (s.size() != s_star.size()) {
    std::ostringstream msg;
    msg << "pancomp: desired features have size " << s_star.size() << ", current " << s.size()
        << "; they must match";
    throw std::invalid_argument(msg.str());
  }
  return blend_weight((feature_centroid(s) - feature_centroid(s_star)).norm(), p);
}

const char* to_string(PanSource source) {
  return source == PanSource::compensation ? "compensation" : "servo";
}

Eigen::VectorXd blend(double mu, const Eigen::VectorXd& q_vs, const Eigen::VectorXd& q_rep,
                      PanSource pan_source) {
  if (!(std::isfinite(mu) && mu > 0 && mu < 1)) {
    std::ostringstream msg;
    msg << "pancomp: mu is " << mu << ", expected a value in (0, 1) (eq. 11)";
    throw std::invalid_argument(msg.str());
  }
  if (q_vs.size() < 2 || q_vs.size() != q_rep.size()) {
    std::ostringstream msg;
    msg << "pancomp: q_vs has " << q_vs.size() << " joints and q_rep " << q_rep.size()
        << ", expected the same number, at least 2 (base joints then the pan)";
    throw std::invalid_argument(msg.str());
  }
  checks::require_finite(q_vs, "pancomp: q_vs");
  checks::require_finite(q_rep, "pancomp: q_rep");
  Eigen::VectorXd q = mu * q_vs + (1 - mu) * q_rep;
  if (pan_source == PanSource::servo) q(q.size() - 1) = q_vs(q_vs.size() - 1);
  return q;
}

}  // namespace hibre::pancomp
