#include "checks/checks.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hibre::checks {

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& what) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        std::ostringstream msg;
        msg << what << ": entry (" << i << ", " << j << ") is " << m(i, j)
            << ", expected a finite number";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

void require_positive(double v, const std::string& what, bool allow_zero) {
  const bool ok = std::isfinite(v) && (allow_zero ? v >= 0 : v > 0);
  if (!ok) {
    std::ostringstream msg;
    msg << what << " is " << v << ", expected a finite number " << (allow_zero ? ">= 0" : "> 0");
    throw std::invalid_argument(msg.str());
  }
}

int require_point_features(const Eigen::VectorXd& s, const std::string& what) {
  if (s.size() == 0 || s.size() % 2 != 0) {
    std::ostringstream msg;
    msg << what << " has size " << s.size()
        << ", expected a non-empty even size (x0, y0, x1, y1, ... per point)";
    throw std::invalid_argument(msg.str());
  }
  require_finite(s, what);
  return static_cast<int>(s.size() / 2);
}

void require_depths(const Eigen::VectorXd& depth, int n, const std::string& what) {
  if (depth.size() != n) {
    std::ostringstream msg;
    msg << what << " has size " << depth.size() << ", expected one depth per point (" << n << ")";
    throw std::invalid_argument(msg.str());
  }
  for (int i = 0; i < n; ++i) {
    if (!(std::isfinite(depth(i)) && depth(i) > 0)) {
      std::ostringstream msg;
      msg << what << "[" << i << "] is " << depth(i) << ", expected a finite depth > 0 (m)";
      throw std::invalid_argument(msg.str());
    }
  }
}

}  // namespace hibre::checks
