#include "render/visp_scene.hpp"

#include <algorithm>
#include <cmath>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

namespace hibre::render {

namespace {

// vpImageSimulator shows a quad when its corners X0..X3 appear clockwise in
// the image (top-left, top-right, bottom-right, bottom-left of the texture).
void add_quad(std::list<vpImageSimulator>& quads, std::vector<std::array<Eigen::Vector3d, 4>>& all,
              const vpImage<unsigned char>& texture, const Eigen::Vector3d (&corners)[4]) {
  all.push_back({corners[0], corners[1], corners[2], corners[3]});
  vpColVector X[4];
  for (int i = 0; i < 4; ++i) {
    X[i].resize(3);
    for (unsigned int k = 0; k < 3; ++k) X[i][k] = corners[i][k];
  }
  quads.emplace_back(vpImageSimulator::GRAY_SCALED);
  quads.back().init(texture, X);
}

vpImage<unsigned char> uniform(unsigned char gray) { return vpImage<unsigned char>(4, 4, gray); }

}  // namespace

VispSceneSimulator::VispSceneSimulator(const Scene& scene, int cylinder_facets,
                                       double floor_margin, int plate_texture_px)
    : background_(scene.background_gray) {
  // Floor: clockwise seen from above, so visible from above.
  double x0 = -50, x1 = 50, y0 = -50, y1 = 50;
  if (!scene.walls.empty()) {
    x0 = y0 = 1e300;
    x1 = y1 = -1e300;
    for (const WallFace& w : scene.walls) {
      for (const Eigen::Vector2d& p : {w.p0, w.p1}) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
      }
    }
    x0 -= floor_margin, y0 -= floor_margin, x1 += floor_margin, y1 += floor_margin;
  }
  add_quad(quads_, corners_, uniform(scene.floor_gray), {{x0, y0, 0}, {x0, y1, 0}, {x1, y1, 0}, {x1, y0, 0}});

  for (const WallFace& w : scene.walls) {  // both sides
    const Eigen::Vector3d a0(w.p0.x(), w.p0.y(), 0), a1(w.p1.x(), w.p1.y(), 0);
    const Eigen::Vector3d up(0, 0, w.height);
    add_quad(quads_, corners_, uniform(w.gray), {a0 + up, a1 + up, a1, a0});
    add_quad(quads_, corners_, uniform(w.gray), {a1 + up, a0 + up, a0, a1});
  }

  for (const Cylinder& c : scene.cylinders) {  // outer facets, seen from outside
    const auto tex = uniform(c.gray);
    for (int k = 0; k < cylinder_facets; ++k) {
      const double t0 = 2 * M_PI * k / cylinder_facets, t1 = 2 * M_PI * (k + 1) / cylinder_facets;
      const Eigen::Vector3d p0(c.centre.x() + c.radius * std::cos(t0),
                               c.centre.y() + c.radius * std::sin(t0), 0);
      const Eigen::Vector3d p1(c.centre.x() + c.radius * std::cos(t1),
                               c.centre.y() + c.radius * std::sin(t1), 0);
      const Eigen::Vector3d up(0, 0, c.height);
      add_quad(quads_, corners_, tex, {p0 + up, p1 + up, p1, p0});
    }
  }

  for (const Plate& p : scene.plates) {
    // Texture row 0 is the plate's top as seen from the front (+y_local up),
    // column 0 its left (-x_local); dots sampled at texel centres.
    const int n = plate_texture_px;
    vpImage<unsigned char> tex(static_cast<unsigned int>(n), static_cast<unsigned int>(n), p.gray);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector2d ab(-p.width / 2 + p.width * j / (n - 1),
                                 p.height / 2 - p.height * i / (n - 1));
        for (const Dot& d : p.dots) {
          if ((ab - d.centre).squaredNorm() <= d.radius * d.radius) {
            tex[static_cast<unsigned int>(i)][static_cast<unsigned int>(j)] = d.gray;
          }
        }
      }
    }
    const double hw = p.width / 2, hh = p.height / 2;
    add_quad(quads_, corners_, tex,
             {p.world_T_plate * Eigen::Vector3d(-hw, hh, 0), p.world_T_plate * Eigen::Vector3d(hw, hh, 0),
              p.world_T_plate * Eigen::Vector3d(hw, -hh, 0),
              p.world_T_plate * Eigen::Vector3d(-hw, -hh, 0)});
  }
}

void VispSceneSimulator::render(const Eigen::Isometry3d& world_T_camera,
                                const Intrinsics& k, vpImage<unsigned char>& out) {
  const auto w = static_cast<unsigned int>(k.width), h = static_cast<unsigned int>(k.height);
  if (out.getWidth() != w || out.getHeight() != h) out.resize(h, w);
  out = background_;
  if (z_buffer_.getRows() != h || z_buffer_.getCols() != w) z_buffer_.resize(h, w);
  z_buffer_ = -1.0;  // ViSP's "nothing yet"

  vpHomogeneousMatrix cMw;
  const Eigen::Matrix4d m = world_T_camera.inverse(Eigen::Isometry).matrix();
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int c = 0; c < 4; ++c) cMw[r][c] = m(r, c);
  }
  const vpCameraParameters cam(k.px, k.py, k.u0, k.v0);
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse(Eigen::Isometry);
  auto corners = corners_.begin();
  for (vpImageSimulator& q : quads_) {
    // ViSP 3.5's setCameraPosition crashes on a quad that clips away entirely
    // (an empty clipped polygon): leave out quads wholly behind the camera.
    double z_max = -1e300;
    for (const Eigen::Vector3d& c : *corners++) z_max = std::max(z_max, (camera_T_world * c).z());
    if (z_max < 0.01) continue;
    q.setCameraPosition(cMw);
    q.getImage(out, cam, z_buffer_);
  }
}

}  // namespace hibre::render
