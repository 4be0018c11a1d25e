#pragma once
// The same Scene rendered the ViSP way, as the benchmark's anchor and a test
// oracle: one vpImageSimulator textured quad per wall side, per plate (its
// dots painted in the texture), per cylinder facet, and one for the floor,
// composed with ViSP's z-buffer variant of getImage.
#include <array>
#include <list>
#include <vector>

#include <Eigen/Geometry>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/robot/vpImageSimulator.h>

#include "render/scene.hpp"

namespace hibre::render {

class VispSceneSimulator {
 public:
  // The floor is a finite quad over the walls' bounding box plus `floor_margin`
  // (ViSP has no infinite plane); cylinders become `cylinder_facets` quads.
  explicit VispSceneSimulator(const Scene& scene, int cylinder_facets = 8,
                              double floor_margin = 1.0, int plate_texture_px = 400);

  void render(const Eigen::Isometry3d& world_T_camera, const Intrinsics& intrinsics,
              vpImage<unsigned char>& out);

  size_t quad_count() const { return quads_.size(); }

 private:
  std::list<vpImageSimulator> quads_;
  std::vector<std::array<Eigen::Vector3d, 4>> corners_;  // world frame, one per quad
  vpMatrix z_buffer_;
  unsigned char background_;
};

}  // namespace hibre::render
