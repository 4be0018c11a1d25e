// What the camera sees of the floor (floor_view.hpp) against ViSP: floor lines
// projected by vpLine (the floor and the vertical plane through the line,
// moved into the camera frame), and back: the floor line and floor points
// behind their images, on hibre2bis and on a camera offset to the side.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpLine.h>

#include "robot/floor_view.hpp"
#include "robot/geometry_yaml.hpp"
#include "robot/kinematics.hpp"

namespace hibre::robot {
namespace {

vpHomogeneousMatrix visp_camera_M_base(const Geometry& g, double pan) {
  const Eigen::Matrix4d m = base_T_camera(g, pan).inverse().matrix();
  vpHomogeneousMatrix h;
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) h[i][j] = m(i, j);
  return h;
}

std::vector<Geometry> geometries() {
  Geometry offset = load_preset("hibre2bis");
  offset.camera_left = 0.07;
  return {load_preset("hibre2bis"), offset};
}

// A floor line of the grid below: a point and a direction in B.
struct Wall {
  Eigen::Vector2d p, d;
};

// Walls left and right at 0.6-2.2 m, along, oblique to and across the base's
// heading, each seen at pan angles from -1.3 to 1.3 rad.
std::vector<std::pair<Wall, double>> walls_and_pans() {
  std::vector<std::pair<Wall, double>> out;
  for (double side : {-1.0, 1.0})
    for (double dist : {0.6, 1.3, 2.2})
      for (double heading : {0.0, 0.4, -0.7, M_PI / 2})
        for (double pan : {-1.3, -0.4, 0.0, 0.9})
          out.push_back({{Eigen::Vector2d(0.5 * dist, side * dist), Eigen::Vector2d(std::cos(heading), std::sin(heading))},
                         pan});
  return out;
}

TEST(FloorView, ProjectionMatchesVpLine) {
  for (const Geometry& g : geometries()) {
    for (const auto& [w, pan] : walls_and_pans()) {
      const Eigen::Vector2d n(-w.d.y(), w.d.x());
      vpLine line;
      line.setWorldCoordinates(0, 0, 1, 0, n.x(), n.y(), 0, -n.dot(w.p));
      line.changeFrame(visp_camera_M_base(g, pan));
      line.projection();
      const ImageLine ours = project_floor_line(g, pan, w.p, w.d);
      const ImageLine visp = same_line_nearest({line.getRho(), line.getTheta()}, ours);
      EXPECT_NEAR(ours.rho, visp.rho, 1e-9);
      EXPECT_NEAR(wrap_angle(ours.theta - visp.theta), 0, 1e-9);
    }
  }
}

TEST(FloorView, FloorPlaneIsTheCameraHeightBelow) {
  const Geometry g = load_preset("hibre2bis");
  for (double pan : {-1.0, 0.0, 0.7}) {
    const CameraPlane P = floor_plane(g, pan);
    // The optical axis is level: the floor is y = height (y down), whatever the pan.
    EXPECT_NEAR(P.A, 0, 1e-12);
    EXPECT_NEAR(P.B, -1, 1e-12);
    EXPECT_NEAR(P.C, 0, 1e-12);
    EXPECT_NEAR(P.D, g.camera_height, 1e-12);
  }
}

TEST(FloorView, BackProjectionInvertsTheProjection) {
  for (const Geometry& g : geometries()) {
    for (const auto& [w, pan] : walls_and_pans()) {
      const auto f = floor_line_of(g, pan, project_floor_line(g, pan, w.p, w.d));
      ASSERT_TRUE(f.has_value());
      const Eigen::Vector2d dir = w.d.normalized();
      EXPECT_NEAR(f->distance, std::abs(dir.x() * w.p.y() - dir.y() * w.p.x()), 1e-9);  // |C to the line|
      EXPECT_NEAR(std::abs(f->direction.dot(dir)), 1, 1e-9);
      // Points of the line ahead of the camera come back from their images.
      const Eigen::Isometry3d camera_T_base = base_T_camera(g, pan).inverse();
      for (double s : {-1.5, 0.0, 2.0}) {
        const Eigen::Vector2d q = w.p + s * dir;
        const Eigen::Vector3d P = camera_T_base * Eigen::Vector3d(q.x(), q.y(), 0);
        if (P.z() < 0.3) continue;
        const auto back = floor_point_of(g, pan, P.x() / P.z(), P.y() / P.z());
        ASSERT_TRUE(back.has_value());
        EXPECT_LT((*back - q).norm(), 1e-9);
      }
    }
  }
  const Geometry g = load_preset("hibre2bis");
  EXPECT_FALSE(floor_point_of(g, 0.3, 0.1, -0.2).has_value());  // above the horizon
  EXPECT_FALSE(floor_point_of(g, 0.3, 0.1, 0.0).has_value());   // on it
}

TEST(FloorView, RefusesUnusableInput) {
  const Geometry g = load_preset("hibre2bis");
  EXPECT_THROW(project_floor_line(g, 0, {1, 1}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(project_floor_line(g, 0, {NAN, 1}, {1, 0}), std::invalid_argument);
  EXPECT_FALSE(floor_point_of(g, 0, NAN, 0.2).has_value());
}

TEST(FloorView, NearestRepresentative) {
  const ImageLine r = same_line_nearest({0.2, 3.0}, {-0.1, -0.2});
  EXPECT_NEAR(r.rho, -0.2, 1e-15);
  EXPECT_NEAR(r.theta, 3.0 - M_PI, 1e-15);
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
}

}  // namespace
}  // namespace hibre::robot
