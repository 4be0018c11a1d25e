#include "render/render.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "render/dots.hpp"
#include "render/image_views.hpp"
#include "render/raster.hpp"

namespace hibre::render {

namespace {

// A plate is mounted on a wall, not inside it: a plate coplanar with a wall,
// or within 1e-4 of its depth, wins.
constexpr double kPlateDepthScale = 1.0 + 1e-4;

detail::Polygon to_camera(const detail::Camera& cam, const Eigen::Vector3d* world, int n) {
  detail::Polygon p;
  for (int i = 0; i < n; ++i) p.push(cam.to_camera(world[i]));
  return detail::clip_near(p, cam.near);
}

}  // namespace

void Renderer::render(const Scene& scene, const Eigen::Isometry3d& world_T_camera,
                      const Intrinsics& intrinsics, const RenderOptions& options, Image8& out) {
  validate(intrinsics);
  validate(options);
  validate_pose(world_T_camera, "render: world_T_camera");
  validate(scene);

  const size_t n = static_cast<size_t>(intrinsics.width) * static_cast<size_t>(intrinsics.height);
  if (out.width != intrinsics.width || out.height != intrinsics.height) {
    out.resize(intrinsics.width, intrinsics.height);
  }
  inverse_depth_.resize(n);
  plate_id_.resize(n);
  const detail::Target target{out.data.data(), inverse_depth_.data(), plate_id_.data(),
                              intrinsics.width, intrinsics.height};
  const detail::Camera cam(world_T_camera, intrinsics, options.near_plane);

  detail::fill_floor(target, cam, scene.floor_gray, scene.background_gray);
  for (const WallFace& wall : scene.walls) {
    const Eigen::Vector3d quad[4] = {{wall.p0.x(), wall.p0.y(), 0},
                                     {wall.p1.x(), wall.p1.y(), 0},
                                     {wall.p1.x(), wall.p1.y(), wall.height},
                                     {wall.p0.x(), wall.p0.y(), wall.height}};
    detail::fill_polygon(target, cam, to_camera(cam, quad, 4), wall.gray, 0, 1.0);
  }
  for (const Cylinder& c : scene.cylinders) detail::fill_cylinder(target, cam, c);
  for (size_t k = 0; k < scene.plates.size(); ++k) {
    const Plate& plate = scene.plates[k];
    const double hw = plate.width / 2, hh = plate.height / 2;
    const Eigen::Vector3d quad[4] = {plate.world_T_plate * Eigen::Vector3d(-hw, -hh, 0),
                                     plate.world_T_plate * Eigen::Vector3d(hw, -hh, 0),
                                     plate.world_T_plate * Eigen::Vector3d(hw, hh, 0),
                                     plate.world_T_plate * Eigen::Vector3d(-hw, hh, 0)};
    detail::fill_polygon(target, cam, to_camera(cam, quad, 4), plate.gray,
                         static_cast<uint16_t>(k + 1), kPlateDepthScale);
  }
  // Dots last: a later plate or cylinder may have hidden part of a plate.
  for (size_t k = 0; k < scene.plates.size(); ++k) {
    detail::draw_plate_dots(target, cam, scene.plates[k], static_cast<uint16_t>(k + 1),
                            options.dot_supersampling);
  }

  cv::Mat img = as_mat(out);
  if (options.blur_sigma > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), options.blur_sigma);
  if (options.noise_sigma > 0) {
    noise_.add(out.data.data(), out.data.size(), options.noise_sigma, options.noise_seed);
  }
}

void render(const Scene& scene, const Eigen::Isometry3d& world_T_camera,
            const Intrinsics& intrinsics, const RenderOptions& options, Image8& out) {
  thread_local Renderer renderer;
  renderer.render(scene, world_T_camera, intrinsics, options, out);
}

}  // namespace hibre::render
