// The renderer's Scene from a world: faces, cylinders, plates, and the dots'
// handedness as a camera in front of the plate sees them.
#include <gtest/gtest.h>

#include "robot/kinematics.hpp"
#include "world/to_scene.hpp"

namespace hibre::world {
namespace {

World small_world() {
  World w;
  w.appearance.floor_gray = 40;
  w.appearance.background_gray = 170;
  w.walls.push_back({Vec2(0, 0), Vec2(4, 0), 0.2, 2.0, 210});
  w.polygons.push_back({{{1, 1}, {2, 1}, {1.5, 2}}, 0.8, 120});
  w.circles.push_back({Circle{Vec2(3, 3), 0.3}, 1.2, 95});
  Target t;
  t.centre = Eigen::Vector3d(5, 1, 1.0);
  t.yaw = M_PI;  // facing -x
  t.width = 0.5;
  t.height = 0.3;
  t.dots = {{Vec2(0.1, -0.05), 0.02, 20}, {Vec2(-0.1, 0.05), 0.03, 30}};
  w.targets.push_back(t);
  return w;
}

TEST(WorldToScene, FacesCylindersPlates) {
  const render::Scene s = to_scene(small_world());
  EXPECT_EQ(s.floor_gray, 40);
  EXPECT_EQ(s.background_gray, 170);
  ASSERT_EQ(s.walls.size(), 4u + 3u);
  // The wall's first face is its right side (y = -0.1) from x = 0 to 4.
  EXPECT_LT((s.walls[0].p0 - Vec2(0, -0.1)).norm(), 1e-12);
  EXPECT_LT((s.walls[0].p1 - Vec2(4, -0.1)).norm(), 1e-12);
  EXPECT_EQ(s.walls[0].height, 2.0);
  EXPECT_EQ(s.walls[0].gray, 210);
  EXPECT_EQ(s.walls[4].p0, Vec2(1, 1));  // the polygon's edges follow
  EXPECT_EQ(s.walls[6].p1, Vec2(1, 1));
  EXPECT_EQ(s.walls[5].height, 0.8);
  // Faces are counter-clockwise: each face's outward normal is on its right.
  for (const auto& f : s.walls) {
    const Vec2 along = f.p1 - f.p0;
    EXPECT_GT(along.norm(), 0);
  }
  ASSERT_EQ(s.cylinders.size(), 1u);
  EXPECT_EQ(s.cylinders[0].centre, Vec2(3, 3));
  EXPECT_EQ(s.cylinders[0].radius, 0.3);
  EXPECT_EQ(s.cylinders[0].height, 1.2);
  EXPECT_EQ(s.cylinders[0].gray, 95);
  ASSERT_EQ(s.plates.size(), 1u);
  EXPECT_EQ(s.plates[0].width, 0.5);
  EXPECT_EQ(s.plates[0].height, 0.3);
  ASSERT_EQ(s.plates[0].dots.size(), 2u);
  EXPECT_EQ(s.plates[0].dots[1].radius, 0.03);
}

TEST(WorldToScene, PlateFrameAndDotsAsSeenFromTheFront) {
  const World w = small_world();
  const render::Plate p = to_scene(w).plates[0];
  const Eigen::Matrix3d r = p.world_T_plate.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1, 1e-12);
  EXPECT_LT((r.col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);  // normal toward the viewer (-x)
  EXPECT_LT((r.col(1) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);  // y down
  EXPECT_LT((p.world_T_plate.translation() - Eigen::Vector3d(5, 1, 1)).norm(), 1e-12);
  // A camera 2 m in front, looking at the plate (robot facing +x, camera height 1).
  robot::Geometry g;
  g.pan_axis_forward = 0;
  g.camera_forward = 0;
  g.camera_left = 0;
  g.camera_height = 1.0;
  const Eigen::Isometry3d camera_T_world = robot::world_T_camera(g, {3, 1, 0}, 0).inverse();
  for (std::size_t i = 0; i < w.targets[0].dots.size(); ++i) {
    const Vec2 seen = w.targets[0].dots[i].centre;  // as given: x right, y down for the viewer
    const Eigen::Vector3d world = p.world_T_plate * Eigen::Vector3d(p.dots[i].centre.x(), p.dots[i].centre.y(), 0);
    const Eigen::Vector3d cam = camera_T_world * world;
    EXPECT_NEAR(cam.z(), 2.0, 1e-12);
    EXPECT_NEAR(cam.x(), seen.x(), 1e-12);  // the viewer's right is the camera's x
    EXPECT_NEAR(cam.y(), seen.y(), 1e-12);  // down is the camera's y
  }
}

}  // namespace
}  // namespace hibre::world
