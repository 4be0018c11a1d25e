#include "render/dots.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/dot_samples.hpp"

namespace hibre::render::detail {

namespace {

constexpr int kMaxSupersampling = 64;  // RenderOptions::dot_supersampling's bound (validate.cpp)

// Image -> plate homography: h = G (u, v, 1), plate point (h0 / h2, h1 / h2).
struct PlateMap {
  Eigen::Matrix3d G;
  // Returns false when the pixel's ray does not meet the plate's plane in front.
  bool map(double u, double v, Eigen::Vector2d& ab) const {
    const Eigen::Vector3d h = G * Eigen::Vector3d(u, v, 1.0);
    if (!(h.z() > 0)) return false;
    ab = h.head<2>() / h.z();
    return true;
  }
};

double coverage(const PlateMap& m, const Dot& dot, int j, int i, int n) {
  const double r = dot.radius;
  Eigen::Vector2d centre;
  if (m.map(j, i, centre)) {
    // The pixel square maps to a convex quadrilateral whose corners lie
    // within rho of the mapped centre, hence so does all of it.
    double rho = 0;
    bool corners_ok = true;
    for (const auto& [du, dv] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
      Eigen::Vector2d c;
      if (!m.map(j + du, i + dv, c)) {
        corners_ok = false;
        break;
      }
      rho = std::max(rho, (c - centre).norm());
    }
    if (corners_ok) {
      const double dc = (centre - dot.centre).norm();
      if (dc + rho <= r) return 1.0;
      if (dc - rho >= r) return 0.0;
    }
  }
  // Straddles the edge: n x n samples at sub-pixel centres. Before the
  // division h is affine in (u, v), so it is stepped, not recomputed; a
  // row's samples are stepped first, then counted n at a time.
  const Eigen::Vector3d step_u = m.G.col(0) / n, step_v = m.G.col(1) / n;
  const Eigen::Vector3d first =
      m.G * Eigen::Vector3d(j - 0.5 + 0.5 / n, i - 0.5 + 0.5 / n, 1.0);
  const double r2 = r * r;
  std::array<double, kMaxSupersampling> hx, hy, hz;
  int inside = 0;
  for (int sv = 0; sv < n; ++sv) {
    Eigen::Vector3d h = first + step_v * sv;
    for (size_t su = 0; su < static_cast<size_t>(n); ++su, h += step_u) {
      hx[su] = h.x();
      hy[su] = h.y();
      hz[su] = h.z();
    }
    inside += samples_inside(hx.data(), hy.data(), hz.data(), n, dot.centre.x(), dot.centre.y(), r2);
  }
  return static_cast<double>(inside) / (n * n);
}

}  // namespace

void draw_plate_dots(const Target& t, const Camera& cam, const Plate& plate, uint16_t plate_id,
                     int supersampling) {
  if (plate.dots.empty()) return;
  const Eigen::Matrix3d R_cp = cam.R_cw * plate.world_T_plate.linear();
  const Eigen::Vector3d t_cp = cam.to_camera(plate.world_T_plate.translation());
  // The camera sees the front when it lies on the +z_local side of the plate.
  if (!(-R_cp.col(2).dot(t_cp) > 0)) return;

  Eigen::Matrix3d M;  // plate (a, b, 1) -> camera-frame point on the plate's plane
  M << R_cp.col(0), R_cp.col(1), t_cp;
  Eigen::Matrix3d K_inv;
  K_inv << 1 / cam.px, 0, -cam.u0 / cam.px, 0, 1 / cam.py, -cam.v0 / cam.py, 0, 0, 1;
  // A point of the plane at depth z has M (a, b, 1) = z (x, y, 1), hence
  // G (u, v, 1) = M^-1 K^-1 (u, v, 1) = (a, b, 1) / z: h2 > 0 in front.
  PlateMap m{M.inverse() * K_inv};

  const size_t w = static_cast<size_t>(t.width);
  for (const Dot& dot : plate.dots) {
    Polygon square;
    for (const auto& [sa, sb] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      const Eigen::Vector2d p = dot.centre + dot.radius * Eigen::Vector2d(sa, sb);
      square.push(R_cp * Eigen::Vector3d(p.x(), p.y(), 0) + t_cp);
    }
    const PixelRect box = projected_bounds(cam, square);
    for (int i = box.v_min; i <= box.v_max; ++i) {
      uint8_t* g = t.gray + static_cast<size_t>(i) * w;
      const uint16_t* id = t.plate_id + static_cast<size_t>(i) * w;
      for (int j = box.u_min; j <= box.u_max; ++j) {
        if (id[j] != plate_id) continue;
        const double c = coverage(m, dot, j, i, supersampling);
        if (c <= 0) continue;
        const double value = g[j] + c * (static_cast<double>(dot.gray) - g[j]);
        g[j] = static_cast<uint8_t>(std::clamp(std::lround(value), 0L, 255L));
      }
    }
  }
}

}  // namespace hibre::render::detail
