// Input checks of the renderer: every message names the field and its value.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/render.hpp"

namespace hibre::render {

namespace {

[[noreturn]] void fail(const std::string& what, double value, const char* rule) {
  std::ostringstream s;
  s << what << " = " << value << ": " << rule;
  throw std::invalid_argument(s.str());
}

void finite(const std::string& what, double v) {
  if (!std::isfinite(v)) fail(what, v, "must be finite");
}

void positive(const std::string& what, double v) {
  if (!(std::isfinite(v) && v > 0)) fail(what, v, "must be finite and > 0");
}

void finite2(const std::string& what, const Eigen::Vector2d& p) {
  finite(what + ".x", p.x());
  finite(what + ".y", p.y());
}

}  // namespace

void validate_pose(const Eigen::Isometry3d& T, const char* what) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      finite(std::string(what) + "(" + std::to_string(r) + "," + std::to_string(c) + ")",
             T.matrix()(r, c));
    }
  }
  const double err = (T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm();
  if (err > 1e-6 || T.linear().determinant() < 0) {
    fail(std::string(what) + " rotation: |R^T R - I|", err, "must be a rotation (det +1)");
  }
}

void validate(const Intrinsics& k) {
  positive("intrinsics.px", k.px);
  positive("intrinsics.py", k.py);
  finite("intrinsics.u0", k.u0);
  finite("intrinsics.v0", k.v0);
  if (k.width <= 0 || k.width > 16384) fail("intrinsics.width", k.width, "must be in 1..16384");
  if (k.height <= 0 || k.height > 16384) fail("intrinsics.height", k.height, "must be in 1..16384");
}

void validate(const RenderOptions& o) {
  positive("options.near_plane", o.near_plane);
  if (!(o.blur_sigma >= 0 && o.blur_sigma <= 100)) fail("options.blur_sigma", o.blur_sigma, "must be in [0, 100]");
  if (!(o.noise_sigma >= 0 && o.noise_sigma <= 255)) fail("options.noise_sigma", o.noise_sigma, "must be in [0, 255]");
  if (o.dot_supersampling < 1 || o.dot_supersampling > 64) {
    fail("options.dot_supersampling", o.dot_supersampling, "must be in 1..64");
  }
}

void validate(const Scene& s) {
  for (size_t i = 0; i < s.walls.size(); ++i) {
    const std::string w = "scene.walls[" + std::to_string(i) + "]";
    finite2(w + ".p0", s.walls[i].p0);
    finite2(w + ".p1", s.walls[i].p1);
    positive(w + ".height", s.walls[i].height);
  }
  for (size_t i = 0; i < s.cylinders.size(); ++i) {
    const std::string c = "scene.cylinders[" + std::to_string(i) + "]";
    finite2(c + ".centre", s.cylinders[i].centre);
    positive(c + ".radius", s.cylinders[i].radius);
    positive(c + ".height", s.cylinders[i].height);
  }
  if (s.plates.size() >= 65535) fail("scene.plates.size()", static_cast<double>(s.plates.size()), "must be < 65535");
  for (size_t i = 0; i < s.plates.size(); ++i) {
    const Plate& p = s.plates[i];
    const std::string name = "scene.plates[" + std::to_string(i) + "]";
    validate_pose(p.world_T_plate, (name + ".world_T_plate").c_str());
    positive(name + ".width", p.width);
    positive(name + ".height", p.height);
    for (size_t k = 0; k < p.dots.size(); ++k) {
      const std::string d = name + ".dots[" + std::to_string(k) + "]";
      finite2(d + ".centre", p.dots[k].centre);
      positive(d + ".radius", p.dots[k].radius);
    }
  }
}

}  // namespace hibre::render
