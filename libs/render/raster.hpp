#pragma once
// Internal to the renderer: the frame buffers, the camera precomputations and
// the scan conversion of planar polygons, of the floor and of cylinders.
#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "render/scene.hpp"

namespace hibre::render::detail {

struct Target {
  uint8_t* gray;
  float* inverse_depth;  // 1/z of the nearest surface so far, 0 = none
  uint16_t* plate_id;    // 1 + plate index of the nearest surface if it is a plate, else 0
  int width, height;
};

struct Camera {
  Camera(const Eigen::Isometry3d& world_T_camera, const Intrinsics& k, double near_plane);
  Eigen::Vector3d to_camera(const Eigen::Vector3d& p_world) const { return R_cw * p_world + t_cw; }
  // Pixel of a camera-frame point with z > 0.
  Eigen::Vector2d pixel(const Eigen::Vector3d& p) const {
    return {px * p.x() / p.z() + u0, py * p.y() / p.z() + v0};
  }
  // Camera-frame direction (x, y, 1) of pixel (u, v): a point at depth z on
  // the pixel's ray is z * ray(u, v).
  Eigen::Vector3d ray(double u, double v) const { return {(u - u0) / px, (v - v0) / py, 1.0}; }

  Eigen::Matrix3d R_cw, R_wc;
  Eigen::Vector3d t_cw, centre_world;
  double px, py, u0, v0, near;
  int width, height;
};

// A convex polygon with few vertices, kept on the stack.
struct Polygon {
  std::array<Eigen::Vector3d, 12> v;
  int n = 0;
  void push(const Eigen::Vector3d& p) { v[static_cast<size_t>(n++)] = p; }
};

// Inclusive pixel rectangle, clipped to the image; empty when u_min > u_max.
struct PixelRect {
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;
  bool empty() const { return u_min > u_max || v_min > v_max; }
  void include(const PixelRect& r);
};

// Sutherland-Hodgman against the plane z = near (camera frame): keeps z >= near.
Polygon clip_near(const Polygon& in, double near);

// Pixel bounds of a camera-frame polygon after near clipping (1 px margin).
PixelRect projected_bounds(const Camera& cam, const Polygon& camera_frame);

// Every pixel: the floor (z = 0) where its ray meets it in front of the camera,
// else the background. Initialises all three buffers.
void fill_floor(const Target& t, const Camera& cam, uint8_t floor_gray, uint8_t background_gray);

// Scan-converts a camera-frame convex polygon already clipped to z >= near.
// depth_scale > 1 lets plates win over a coplanar wall (a plate is mounted on
// it, not inside it).
void fill_polygon(const Target& t, const Camera& cam, const Polygon& clipped, uint8_t gray,
                  uint16_t plate_id, double depth_scale);

// Ray-casts the cylinder's side and top cap in its projected bounding box.
void fill_cylinder(const Target& t, const Camera& cam, const Cylinder& c);

}  // namespace hibre::render::detail
