#include "lines/bench_lines.hpp"

#include <ctime>
#include <cmath>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/me/vpMe.h>
#include <visp3/me/vpMeLine.h>

#include "lines/detector.hpp"
#include "lines/line_tracker.hpp"
#include "render/image_views.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"

namespace hibre::lines {

namespace {

// The thread's CPU time, not the wall clock: on a shared machine (2 cores,
// builds running) preemption would otherwise dominate the upper quantiles.
struct Clock {
  using time_point = double;
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};
double seconds_since(double t0) { return Clock::now() - t0; }

// 200 frames at 25 Hz: the camera drives 4 m along a left wall 1 m away,
// panned left by 0.35-0.45 rad, with light sensor noise.
std::vector<render::Image8> make_frames(int n) {
  render::Scene scene;
  scene.floor_gray = 50;
  scene.background_gray = 150;
  scene.walls.push_back({{-5, 1}, {1000, 1}, 2.5, 200});
  render::Renderer renderer;
  render::RenderOptions o;
  o.noise_sigma = 2;
  std::vector<render::Image8> frames(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    o.noise_seed = static_cast<uint64_t>(i);
    renderer.render(scene, render::camera_looking({4.0 * s, 0.2 * s, 1.05}, 0.35 + 0.1 * std::sin(2 * M_PI * s)),
                    render::Intrinsics{}, o, frames[static_cast<size_t>(i)]);
  }
  return frames;
}

LineConfig config() {
  LineConfig c;
  c.side = Side::left;
  return c;
}

}  // namespace

void bench_lines(hibre::bench::Report& report) {
  const int n = 200;
  std::vector<render::Image8> frames = make_frames(n);

  std::vector<double> track_s;
  int tracked = 0;
  for (int rep = 0; rep < 3; ++rep) {  // repeat to steady the quantiles
    LineTracker tracker(config());
    for (int i = 0; i < n; ++i) {
      const render::Image8& img = frames[static_cast<size_t>(i)];
      const auto t0 = Clock::now();
      const LineOutput o = tracker.process(image_codec::GrayView(img.data.data(), img.width, img.height), i * 0.04);
      const double dt = seconds_since(t0);
      if (i > 0 && o.state == LineState::tracking) track_s.push_back(dt);
      if (rep == 0 && o.valid) ++tracked;
    }
  }

  // The anchor: ViSP's moving edges alone (what hibre adds on top: the
  // sub-pixel fit, the probes, the wall's end).
  std::vector<double> visp_s;
  for (int rep = 0; rep < 3; ++rep) {
    const auto det = detect_boundary(
        image_codec::GrayView(frames[0].data.data(), frames[0].width, frames[0].height), config());
    if (!det) break;
    vpMe me;
    me.setRange(20);
    me.setThreshold(5000);
    me.setSampleStep(6);
    vpMeLine line;
    line.setMe(&me);
    line.setDisplay(vpMeSite::NONE);
    vpImage<unsigned char> I0 = render::as_vpimage(frames[0]);
    line.initTracking(I0, vpImagePoint(det->extent.far.y(), det->extent.far.x()),
                      vpImagePoint(det->extent.near.y(), det->extent.near.x()));
    try {
      for (int i = 1; i < n; ++i) {
        vpImage<unsigned char> I = render::as_vpimage(frames[static_cast<size_t>(i)]);
        const auto t0 = Clock::now();
        line.track(I);
        visp_s.push_back(seconds_since(t0));
      }
    } catch (const vpException&) {
    }
  }

  std::vector<double> detect_s;
  for (int i = 0; i < n; i += 10) {
    const render::Image8& img = frames[static_cast<size_t>(i)];
    const auto t0 = Clock::now();
    (void)detect_boundary(image_codec::GrayView(img.data.data(), img.width, img.height), config());
    detect_s.push_back(seconds_since(t0));
  }

  const bool anchor = !visp_s.empty();
  report.add({"lines: tracking, median CPU time per 640x480 frame", 1e3 * bench::median(track_s), "ms",
              anchor ? std::optional<double>(1e3 * bench::median(visp_s)) : std::nullopt, "vpMeLine::track alone",
              "< 2"});
  report.add({"lines: tracking, p90 per frame", 1e3 * bench::quantile(track_s, 0.9), "ms",
              anchor ? std::optional<double>(1e3 * bench::quantile(visp_s, 0.9)) : std::nullopt,
              "vpMeLine::track alone", "< 2"});
  report.add({"lines: tracking, p99 per frame", 1e3 * bench::quantile(track_s, 0.99), "ms",
              anchor ? std::optional<double>(1e3 * bench::quantile(visp_s, 0.99)) : std::nullopt,
              "vpMeLine::track alone", "< 2"});
  report.add({"lines: detection (Canny + HoughLinesP + checks), median", 1e3 * bench::median(detect_s), "ms",
              std::nullopt, "", ""});
  report.add({"lines: frames tracked of the approach", static_cast<double>(tracked), "frames", std::nullopt, "",
              "200"});
}

}  // namespace hibre::lines
