#include "tracker/bench_tracker.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include <visp3/blob/vpDot2.h>

#include "tracker/detector.hpp"
#include "render/image_views.hpp"
#include "render/projection.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"
#include "tracker/tracker.hpp"

namespace hibre::tracker {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Frames {
  std::vector<render::Image8> images;
  std::vector<std::array<Eigen::Vector2d, 4>> truth;  // TL, TR, BR, BL seen upright
};

// An approach from 4 m to 1.5 m while panning, 25 frames/s, light sensor
// noise. (vpDot2 loses the dots, 2.4 px in radius, from 5 m.)
Frames make_frames(const render::Scene& scene, int n) {
  Frames f;
  const render::Intrinsics k;
  render::Renderer renderer;
  render::RenderOptions o;
  o.noise_sigma = 2;
  const render::Plate& p = scene.plates[0];
  for (int i = 0; i < n; ++i) {
    const double t = i * 0.04, s = t / (n * 0.04);
    const Eigen::Isometry3d T = render::camera_looking(
        {4.0 + 2.5 * s, 2.7 + 0.5 * s, 0.9 + 0.2 * s}, 0.15 * std::sin(2 * M_PI * t / 3));
    o.noise_seed = static_cast<uint64_t>(i);
    f.images.emplace_back();
    renderer.render(scene, T, k, o, f.images.back());
    std::array<Eigen::Vector2d, 4> truth;
    const int order[4] = {3, 2, 1, 0};  // four_dot_plate's dots seen upright
    for (int d = 0; d < 4; ++d) {
      truth[static_cast<size_t>(d)] = *render::project_to_pixel(T, k, render::dot_centre_world(p, p.dots[static_cast<size_t>(order[d])]));
    }
    f.truth.push_back(truth);
  }
  return f;
}

}  // namespace

void bench_tracker(hibre::bench::Report& report) {
  const render::Scene scene = render::typical_room();
  const int n = 200;
  Frames frames = make_frames(scene, n);
  const render::Intrinsics k;
  TrackerConfig config;
  config.camera = {k.px, k.py, k.u0, k.v0};

  // hibre's tracker (detection on the first frame, then windows).
  std::vector<double> ours_s, ours_err;
  int ours_tracked = 0;
  for (int rep = 0; rep < 3; ++rep) {  // repeat to steady the medians
    TargetTracker tracker(config);
    for (int i = 0; i < n; ++i) {
      const render::Image8& img = frames.images[static_cast<size_t>(i)];
      const auto t0 = Clock::now();
      const TrackerOutput o = tracker.process(GrayView(img.data.data(), img.width, img.height), i * 0.04);
      const double dt = seconds_since(t0);
      if (i > 0) ours_s.push_back(dt);  // tracking frames only
      if (rep == 0 && o.state == TrackerState::tracking) {
        ++ours_tracked;
        for (size_t d = 0; d < 4; ++d) ours_err.push_back((o.points[d].pixel - frames.truth[static_cast<size_t>(i)][d]).norm());
      }
    }
  }

  // ViSP's vpDot2 on the same frames, started on the true dot positions.
  std::vector<double> visp_s, visp_err;
  int visp_tracked = 0;
  for (int rep = 0; rep < 3; ++rep) {
    std::array<vpDot2, 4> dots;
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      vpImage<unsigned char> I = render::as_vpimage(frames.images[static_cast<size_t>(i)]);
      const auto t0 = Clock::now();
      try {
        for (size_t d = 0; d < 4; ++d) {
          if (i == 0) {
            const Eigen::Vector2d& t = frames.truth[0][d];
            dots[d].setGraphics(false);
            dots[d].initTracking(I, vpImagePoint(std::round(t.y()), std::round(t.x())));
          } else {
            dots[d].track(I);
          }
        }
      } catch (const vpException&) {
        ok = false;  // lost: the rest is not comparable
      }
      const double dt = seconds_since(t0);
      if (!ok) break;
      if (i > 0) visp_s.push_back(dt);
      if (rep == 0) {
        ++visp_tracked;
        for (size_t d = 0; d < 4; ++d) {
          const vpImagePoint c = dots[d].getCog();
          visp_err.push_back((Eigen::Vector2d(c.get_u(), c.get_v()) - frames.truth[static_cast<size_t>(i)][d]).norm());
        }
      }
    }
  }

  // Full-frame detection alone.
  std::vector<double> detect_s;
  TargetDetector detector(config.detector);
  for (int i = 0; i < n; i += 2) {
    const render::Image8& img = frames.images[static_cast<size_t>(i)];
    const auto t0 = Clock::now();
    detector.detect(GrayView(img.data.data(), img.width, img.height));
    detect_s.push_back(seconds_since(t0));
  }

  report.add({"tracker time per 640x480 frame (4 dots)", bench::median(ours_s) * 1e6, "us",
              bench::median(visp_s) * 1e6, "vpDot2 x4", "ratio <= 1 (no slower than vpDot2)"});
  report.add({"tracker full-frame detection time", bench::median(detect_s) * 1e6, "us", std::nullopt, "", ""});
  report.add({"tracker centroid error (median)", bench::median(ours_err), "px", bench::median(visp_err),
              "vpDot2 x4", "< 0.5 px"});
  report.add({"tracker centroid error (95th percentile)", bench::quantile(ours_err, 0.95), "px",
              bench::quantile(visp_err, 0.95), "vpDot2 x4", "< 0.5 px"});
  report.add({"tracker frames tracked of " + std::to_string(n), static_cast<double>(ours_tracked), "frames",
              static_cast<double>(visp_tracked), "vpDot2 x4", ""});
}

}  // namespace hibre::tracker
