#include "render/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/depth_span.hpp"

namespace hibre::render::detail {

Camera::Camera(const Eigen::Isometry3d& world_T_camera, const Intrinsics& k, double near_plane)
    : R_wc(world_T_camera.linear()),
      centre_world(world_T_camera.translation()),
      px(k.px), py(k.py), u0(k.u0), v0(k.v0), near(near_plane),
      width(k.width), height(k.height) {
  R_cw = R_wc.transpose();
  t_cw = -R_cw * centre_world;
}

void PixelRect::include(const PixelRect& r) {
  if (r.empty()) return;
  if (empty()) {
    *this = r;
    return;
  }
  u_min = std::min(u_min, r.u_min);
  v_min = std::min(v_min, r.v_min);
  u_max = std::max(u_max, r.u_max);
  v_max = std::max(v_max, r.v_max);
}

Polygon clip_near(const Polygon& in, double near) {
  Polygon out;
  for (int i = 0; i < in.n; ++i) {
    const Eigen::Vector3d& a = in.v[static_cast<size_t>(i)];
    const Eigen::Vector3d& b = in.v[static_cast<size_t>((i + 1) % in.n)];
    const bool a_in = a.z() >= near, b_in = b.z() >= near;
    if (a_in) out.push(a);
    if (a_in != b_in) {
      const double s = (near - a.z()) / (b.z() - a.z());
      Eigen::Vector3d p = a + s * (b - a);
      p.z() = near;  // exactly on the plane, so that the projection is finite
      out.push(p);
    }
  }
  return out;
}

namespace {

// Clamped to a range that converts to int safely: projected points near the
// near plane may land far outside the image.
int clamp_to_int(double x, int lo, int hi) {
  if (!(x > lo)) return lo;  // also catches NaN
  if (x > hi) return hi;
  return static_cast<int>(x);
}

}  // namespace

PixelRect projected_bounds(const Camera& cam, const Polygon& camera_frame) {
  const Polygon p = clip_near(camera_frame, cam.near);
  PixelRect r;
  if (p.n == 0) return r;
  double umin = std::numeric_limits<double>::infinity(), vmin = umin;
  double umax = -umin, vmax = -umin;
  for (int i = 0; i < p.n; ++i) {
    const Eigen::Vector2d q = cam.pixel(p.v[static_cast<size_t>(i)]);
    umin = std::min(umin, q.x());
    umax = std::max(umax, q.x());
    vmin = std::min(vmin, q.y());
    vmax = std::max(vmax, q.y());
  }
  r.u_min = clamp_to_int(std::floor(umin) - 1, 0, cam.width - 1);
  r.u_max = clamp_to_int(std::ceil(umax) + 1, -1, cam.width - 1);
  r.v_min = clamp_to_int(std::floor(vmin) - 1, 0, cam.height - 1);
  r.v_max = clamp_to_int(std::ceil(vmax) + 1, -1, cam.height - 1);
  if (umax < 0 || vmax < 0 || umin > cam.width - 1 || vmin > cam.height - 1) return PixelRect{};
  return r;
}

void fill_floor(const Target& t, const Camera& cam, uint8_t floor_gray, uint8_t background_gray) {
  const size_t w = static_cast<size_t>(t.width);
  const double cz = cam.centre_world.z();
  // Floor plane in the camera frame: n . X = -cz with n = R_cw e_z, so along
  // the ray z * (x, y, 1): 1/z = -(n . (x, y, 1)) / cz, affine in (u, v).
  const bool has_floor = std::abs(cz) > 1e-12;
  const Eigen::Vector3d n = cam.R_cw.col(2);
  const double A = has_floor ? -n.x() / (cam.px * cz) : 0.0;
  const double B = has_floor ? -n.y() / (cam.py * cz) : 0.0;
  const double C =
      has_floor ? -(n.z() - n.x() * cam.u0 / cam.px - n.y() * cam.v0 / cam.py) / cz : 0.0;
  const double inv_near = 1.0 / cam.near;
  for (int i = 0; i < t.height; ++i) {
    uint8_t* g = t.gray + static_cast<size_t>(i) * w;
    float* z = t.inverse_depth + static_cast<size_t>(i) * w;
    std::fill(t.plate_id + static_cast<size_t>(i) * w, t.plate_id + (static_cast<size_t>(i) + 1) * w,
              uint16_t{0});
    // Each buffer is written once: background, floor span, background.
    auto background = [&](int from, int to) {  // [from, to)
      if (from >= to) return;
      std::fill(g + from, g + to, background_gray);
      std::fill(z + from, z + to, 0.0f);
    };
    if (!has_floor) {
      background(0, t.width);
      continue;
    }
    const double row = B * i + C;
    auto on_floor = [&](int j) {
      const double iz = A * j + row;
      return iz > 0 && iz <= inv_near;
    };
    // The floor's pixels on a row form one interval (1/z is affine in u):
    // find it analytically, then settle its ends with the exact predicate.
    int j0 = 0, j1 = t.width - 1;
    if (A == 0) {
      if (!on_floor(0)) {
        background(0, t.width);
        continue;
      }
    } else {
      const double a = -row / A, b = (inv_near - row) / A;  // where 1/z = 0 and 1/z = 1/near
      const double lo = std::min(a, b), hi = std::max(a, b);
      j0 = clamp_to_int(std::ceil(lo), 0, t.width);
      j1 = clamp_to_int(std::floor(hi), -1, t.width - 1);
      while (j0 > 0 && on_floor(j0 - 1)) --j0;
      while (j0 <= j1 && !on_floor(j0)) ++j0;
      while (j1 < t.width - 1 && on_floor(j1 + 1)) ++j1;
      while (j1 >= j0 && !on_floor(j1)) --j1;
    }
    j1 = std::max(j1, j0 - 1);  // an empty span: all background
    background(0, j0);
    background(j1 + 1, t.width);
    std::fill(g + j0, g + j1 + 1, floor_gray);
    for (int j = j0; j <= j1; ++j) z[j] = static_cast<float>(A * j + row);  // vectorized by the compiler
  }
}

void fill_polygon(const Target& t, const Camera& cam, const Polygon& p, uint8_t gray,
                  uint16_t plate_id, double depth_scale) {
  if (p.n < 3) return;
  // Newell's normal is robust for the slightly non-planar vertex sets that
  // clipping produces.
  Eigen::Vector3d n = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < p.n; ++i) {
    const Eigen::Vector3d& a = p.v[static_cast<size_t>(i)];
    const Eigen::Vector3d& b = p.v[static_cast<size_t>((i + 1) % p.n)];
    n += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                         (a.x() - b.x()) * (a.y() + b.y()));
    mean += a;
  }
  mean /= p.n;
  const double d = n.dot(mean);
  if (!(std::abs(d) > 1e-12 * n.norm())) return;  // seen edge-on (or degenerate): no pixels
  // 1/z = n . (x, y, 1) / d along the pixel's ray.
  const double A = n.x() / (cam.px * d) * depth_scale;
  const double B = n.y() / (cam.py * d) * depth_scale;
  const double C = (n.z() - n.x() * cam.u0 / cam.px - n.y() * cam.v0 / cam.py) / d * depth_scale;

  std::array<Eigen::Vector2d, 12> q;
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (int i = 0; i < p.n; ++i) {
    q[static_cast<size_t>(i)] = cam.pixel(p.v[static_cast<size_t>(i)]);
    vmin = std::min(vmin, q[static_cast<size_t>(i)].y());
    vmax = std::max(vmax, q[static_cast<size_t>(i)].y());
  }
  const int i0 = clamp_to_int(std::ceil(vmin), 0, t.height);
  const int i1 = clamp_to_int(std::floor(vmax), -1, t.height - 1);
  const size_t w = static_cast<size_t>(t.width);
  for (int i = i0; i <= i1; ++i) {
    const double v = i;
    double umin = std::numeric_limits<double>::infinity(), umax = -umin;
    for (int k = 0; k < p.n; ++k) {
      const Eigen::Vector2d& a = q[static_cast<size_t>(k)];
      const Eigen::Vector2d& b = q[static_cast<size_t>((k + 1) % p.n)];
      if ((a.y() <= v && v <= b.y()) || (b.y() <= v && v <= a.y())) {
        double u;
        if (a.y() == b.y()) {
          umin = std::min({umin, a.x(), b.x()});
          umax = std::max({umax, a.x(), b.x()});
          continue;
        }
        u = a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        umin = std::min(umin, u);
        umax = std::max(umax, u);
      }
    }
    const int j0 = clamp_to_int(std::ceil(umin), 0, t.width);
    const int j1 = clamp_to_int(std::floor(umax), -1, t.width - 1);
    const size_t at = static_cast<size_t>(i) * w;
    depth_span(t.inverse_depth + at, t.gray + at, t.plate_id + at, j0, j1, A, B * v + C, gray, plate_id);
  }
}

void fill_cylinder(const Target& t, const Camera& cam, const Cylinder& c) {
  // Bounds: the projection of the cylinder's axis-aligned box, face by face.
  const double x0 = c.centre.x() - c.radius, x1 = c.centre.x() + c.radius;
  const double y0 = c.centre.y() - c.radius, y1 = c.centre.y() + c.radius;
  const double h = c.height;
  const Eigen::Vector3d corner[8] = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0},
                                     {x0, y0, h}, {x1, y0, h}, {x1, y1, h}, {x0, y1, h}};
  static const int faces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  PixelRect box;
  for (const auto& f : faces) {
    Polygon face;
    for (int k : f) face.push(cam.to_camera(corner[k]));
    box.include(projected_bounds(cam, face));
  }
  if (box.empty()) return;

  // World direction of the ray through pixel (u, v), scaled so that the
  // parameter along it is the camera depth z: affine in (u, v).
  const Eigen::Vector3d du = cam.R_wc.col(0) / cam.px, dv = cam.R_wc.col(1) / cam.py;
  const Eigen::Vector3d d0 = cam.R_wc.col(2) - du * cam.u0 - dv * cam.v0;
  const Eigen::Vector3d& o = cam.centre_world;
  const double ox = o.x() - c.centre.x(), oy = o.y() - c.centre.y();
  const double r2 = c.radius * c.radius;
  const double cc = ox * ox + oy * oy - r2;
  const size_t w = static_cast<size_t>(t.width);
  for (int i = box.v_min; i <= box.v_max; ++i) {
    const Eigen::Vector3d row = d0 + dv * i;
    uint8_t* g = t.gray + static_cast<size_t>(i) * w;
    float* zb = t.inverse_depth + static_cast<size_t>(i) * w;
    uint16_t* id = t.plate_id + static_cast<size_t>(i) * w;
    for (int j = box.u_min; j <= box.u_max; ++j) {
      const Eigen::Vector3d d = row + du * j;
      double best = std::numeric_limits<double>::infinity();
      // Side: |o_xy + z d_xy - centre|^2 = r^2, nearest root in front within the height.
      const double a = d.x() * d.x() + d.y() * d.y();
      if (a > 0) {
        const double b = 2 * (ox * d.x() + oy * d.y());
        const double disc = b * b - 4 * a * cc;
        if (disc >= 0) {
          const double s = std::sqrt(disc);
          for (const double z : {(-b - s) / (2 * a), (-b + s) / (2 * a)}) {
            const double hz = o.z() + z * d.z();
            if (z >= cam.near && hz >= 0 && hz <= h) {
              best = z;
              break;
            }
          }
        }
      }
      // Top cap (the bottom one lies on the floor).
      if (d.z() != 0) {
        const double z = (h - o.z()) / d.z();
        if (z >= cam.near && z < best) {
          const double qx = ox + z * d.x(), qy = oy + z * d.y();
          if (qx * qx + qy * qy <= r2) best = z;
        }
      }
      if (best == std::numeric_limits<double>::infinity()) continue;
      const float iz = static_cast<float>(1.0 / best);
      if (iz > zb[j]) {
        zb[j] = iz;
        g[j] = c.gray;
        id[j] = 0;
      }
    }
  }
}

}  // namespace hibre::render::detail
