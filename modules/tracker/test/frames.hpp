#pragma once
// Test frames from the renderer (libs/render) with their ground truth.
#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "tracker/config.hpp"
#include "image_codec/gray_view.hpp"
#include "render/image8.hpp"
#include "render/render.hpp"
#include "render/scene.hpp"

namespace hibre::tracker::test {

struct TruthFrame {
  render::Image8 image;
  // Pinhole projections of the target's dot centres, in the tracker's order
  // (top-left, top-right, bottom-right, bottom-left as seen upright), or
  // nothing when a dot is behind the camera.
  std::array<std::optional<Eigen::Vector2d>, 4> truth;
};

// The typical room of scene_builders.hpp; the target is scene.plates[0],
// built by four_dot_plate and facing the viewer.
TruthFrame render_frame(const render::Scene& scene, const Eigen::Isometry3d& world_T_camera,
                        const render::RenderOptions& options = {});

inline image_codec::GrayView view(const render::Image8& img) { return image_codec::GrayView(img.data.data(), img.width, img.height); }

// Camera intrinsics of render::Intrinsics{} for the tracker.
TrackerConfig default_config();

}  // namespace hibre::tracker::test
