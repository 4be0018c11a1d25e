#pragma once
#include <cstdint>
#include <vector>
#include <Eigen/Geometry>
namespace hibre::render {
// World frame: z up, metres. The floor is the plane z = 0.
struct WallFace { Eigen::Vector2d p0, p1; double height = 2.5; uint8_t gray = 200; };  // vertical quad from z=0 to height
struct Cylinder { Eigen::Vector2d centre; double radius = 0.075; double height = 1.0; uint8_t gray = 90; };
struct Dot { Eigen::Vector2d centre; double radius = 0.02; uint8_t gray = 20; };       // in the plate's local (x right, y down) frame, metres, origin at the plate's centre
struct Plate { Eigen::Isometry3d world_T_plate; double width = 0.4, height = 0.4; uint8_t gray = 240; std::vector<Dot> dots; };  // plate plane z_local = 0, normal +z_local points toward the viewer
struct Scene { uint8_t floor_gray = 60; uint8_t background_gray = 150; std::vector<WallFace> walls; std::vector<Cylinder> cylinders; std::vector<Plate> plates; };
struct Intrinsics { double px = 600, py = 600, u0 = 320, v0 = 240; int width = 640, height = 480; };  // pinhole, no distortion (ViSP's vpCameraParameters px, py, u0, v0)
}
