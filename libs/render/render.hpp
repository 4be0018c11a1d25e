#pragma once
// Camera frames of a Scene: 8-bit gray perspective images (pinhole, no
// distortion) of the floor, the walls, the cylinders and the target plates
// with their dots, with occlusion (an inverse-depth buffer), near-plane
// clipping, anti-aliased dots, optional blur and seeded Gaussian noise.
//
// Method: planar parts (floor, walls, plates) are scan-converted: for a plane,
// 1/depth is affine in the pixel coordinates, so each pixel costs one
// multiply-add and a compare. Cylinders are ray-cast per pixel inside their
// projected bounding box. Dots are drawn last, on the pixels where their plate
// is the visible surface, with an exact per-pixel coverage (the pixel square is
// mapped onto the plate by the image->plate homography and supersampled only
// where it straddles the dot's edge), so that dot centroids are sub-pixel
// accurate. Everything else is sampled at pixel centres (hard edges).
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "render/image8.hpp"
#include "render/noise.hpp"
#include "render/scene.hpp"

namespace hibre::render {

struct RenderOptions {
  double near_plane = 0.01;    // metres: nothing closer to the camera centre along z is drawn
  double blur_sigma = 0;       // pixels; 0 = no blur (Gaussian, applied before the noise)
  double noise_sigma = 0;      // gray levels; 0 = no noise (Gaussian, rounded, saturated to 0..255)
  uint64_t noise_seed = 0;     // same seed, same noise; a simulator passes e.g. seed + frame index
  int dot_supersampling = 16;  // samples per axis in pixels on a dot's edge (1..64)
};

// Holds the depth and plate-id buffers between frames so that rendering does
// not allocate. Not thread-safe: use one Renderer per thread.
class Renderer {
 public:
  // Throws std::invalid_argument naming the bad field (negative radius, NaN
  // pose, zero focal length, ...). `out` is resized to the intrinsics' size.
  void render(const Scene& scene, const Eigen::Isometry3d& world_T_camera,
              const Intrinsics& intrinsics, const RenderOptions& options, Image8& out);

 private:
  std::vector<float> inverse_depth_;   // 1/z of the visible surface, 0 = nothing (background)
  std::vector<uint16_t> plate_id_;     // 1 + index of the plate visible at the pixel, 0 = none
  GaussianNoise noise_;
};

// Convenience: one Renderer per calling thread.
void render(const Scene& scene, const Eigen::Isometry3d& world_T_camera,
            const Intrinsics& intrinsics, const RenderOptions& options, Image8& out);

// Throw std::invalid_argument with the offending field's name and value.
void validate(const Scene& scene);
void validate(const Intrinsics& intrinsics);
void validate(const RenderOptions& options);
void validate_pose(const Eigen::Isometry3d& world_T_camera, const char* what);

}  // namespace hibre::render
