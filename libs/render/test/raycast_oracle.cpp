#include "raycast_oracle.hpp"

#include <cmath>
#include <limits>

namespace hibre::render::test {

int raycast_gray(const Scene& scene, const Eigen::Isometry3d& T, const Intrinsics& k, double u,
                 double v, double near_plane) {
  const Eigen::Vector3d o = T.translation();
  // Parameterised by camera depth: point(t) = o + t * d.
  const Eigen::Vector3d d = T.linear() * Eigen::Vector3d((u - k.u0) / k.px, (v - k.v0) / k.py, 1);
  double best = std::numeric_limits<double>::infinity();
  int gray = scene.background_gray;
  auto offer = [&](double t, int g) {
    if (t >= near_plane && t < best) {
      best = t;
      gray = g;
    }
  };
  if (d.z() != 0) offer(-o.z() / d.z(), scene.floor_gray);
  for (const WallFace& w : scene.walls) {
    // o_xy + t d_xy = p0 + s (p1 - p0): Cramer's rule.
    const Eigen::Vector2d e = w.p1 - w.p0, r = w.p0 - o.head<2>();
    const double det = d.x() * (-e.y()) - d.y() * (-e.x());
    if (std::abs(det) < 1e-15) continue;
    const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / det;
    const double s = (d.x() * r.y() - d.y() * r.x()) / det;
    const double z = o.z() + t * d.z();
    if (s >= 0 && s <= 1 && z >= 0 && z <= w.height) offer(t, w.gray);
  }
  for (const Cylinder& c : scene.cylinders) {
    const Eigen::Vector2d oc = o.head<2>() - c.centre, dd = d.head<2>();
    const double a = dd.squaredNorm(), b = 2 * oc.dot(dd), cc = oc.squaredNorm() - c.radius * c.radius;
    const double disc = b * b - 4 * a * cc;
    if (a > 0 && disc >= 0) {
      for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) {
        const double z = o.z() + t * d.z();
        if (z >= 0 && z <= c.height && t >= near_plane) {
          offer(t, c.gray);
          break;
        }
      }
    }
    if (d.z() != 0) {
      const double t = (c.height - o.z()) / d.z();
      if ((oc + t * dd).norm() <= c.radius) offer(t, c.gray);
    }
  }
  for (const Plate& p : scene.plates) {
    const Eigen::Isometry3d plate_T_world = p.world_T_plate.inverse(Eigen::Isometry);
    const Eigen::Vector3d ol = plate_T_world * o, dl = plate_T_world.linear() * d;
    if (dl.z() == 0) continue;
    const double t = -ol.z() / dl.z();
    const Eigen::Vector2d ab = (ol + t * dl).head<2>();
    if (std::abs(ab.x()) > p.width / 2 || std::abs(ab.y()) > p.height / 2) continue;
    int g = p.gray;
    if (ol.z() > 0) {  // the printed face
      for (const Dot& dot : p.dots) {
        if ((ab - dot.centre).norm() <= dot.radius) g = dot.gray;
      }
    }
    offer(t, g);
  }
  return gray;
}

ProjectedDisk project_disk(const Eigen::Isometry3d& world_T_camera, const Intrinsics& k,
                           const Plate& plate, const Dot& dot) {
  const Eigen::Isometry3d camera_T_plate = world_T_camera.inverse(Eigen::Isometry) * plate.world_T_plate;
  const Eigen::Matrix3d R = camera_T_plate.linear();
  // H maps dot-centred plate coordinates (alpha, beta, 1) to camera-frame points.
  Eigen::Matrix3d H;
  H << R.col(0), R.col(1), camera_T_plate * Eigen::Vector3d(dot.centre.x(), dot.centre.y(), 0);
  Eigen::Matrix3d K;
  K << k.px, 0, k.u0, 0, k.py, k.v0, 0, 0, 1;
  const Eigen::Matrix3d KH = K * H;
  // Dual conic of the circle alpha^2 + beta^2 = r^2, carried into the image;
  // a conic's centre is the pole of the line at infinity: C* (0, 0, 1).
  const Eigen::Matrix3d Q_dual = Eigen::Vector3d(1, 1, -1 / (dot.radius * dot.radius)).asDiagonal();
  const Eigen::Matrix3d C_dual = KH * Q_dual * KH.transpose();
  ProjectedDisk out;
  out.ellipse_centre = C_dual.col(2).head<2>() / C_dual(2, 2);
  const Eigen::Matrix3d C = C_dual.inverse();
  out.area = M_PI * std::abs(C.determinant()) / std::pow(C.topLeftCorner<2, 2>().determinant(), 1.5);
  return out;
}

}  // namespace hibre::render::test
