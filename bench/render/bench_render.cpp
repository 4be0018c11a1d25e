#include "render/bench_render.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "image_codec/image_codec.hpp"
#include "render/image_views.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"
#include "render/visp_scene.hpp"

namespace hibre::render {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<Eigen::Isometry3d> camera_path(int n) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    poses.push_back(camera_looking(Eigen::Vector3d(1.5 + 3.5 * s, 3.0 + 0.4 * std::sin(6 * s), 0.8),
                                   0.3 * std::sin(4 * M_PI * s)));
  }
  return poses;
}

template <class F>
std::vector<double> time_frames(const std::vector<Eigen::Isometry3d>& poses, F&& render_one) {
  std::vector<double> seconds;
  for (const auto& pose : poses) {
    const auto t0 = Clock::now();
    render_one(pose);
    seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return seconds;
}

}  // namespace

void bench_render(hibre::bench::Report& report) {
  const Scene scene = typical_room();
  const Intrinsics k;
  const auto poses = camera_path(400);
  Renderer renderer;
  Image8 img;

  RenderOptions plain;
  renderer.render(scene, poses[0], k, plain, img);  // warm-up: buffers allocated
  const double hibre_s = bench::median(
      time_frames(poses, [&](const Eigen::Isometry3d& T) { renderer.render(scene, T, k, plain, img); }));

  RenderOptions degraded;
  degraded.blur_sigma = 1.0;
  degraded.noise_sigma = 3.0;
  uint64_t seed = 0;
  const double degraded_s = bench::median(time_frames(poses, [&](const Eigen::Isometry3d& T) {
    degraded.noise_seed = seed++;
    renderer.render(scene, T, k, degraded, img);
  }));

  VispSceneSimulator visp(scene);
  vpImage<unsigned char> I;
  std::vector<Eigen::Isometry3d> visp_poses;  // ViSP is slow: every 10th pose
  for (size_t i = 0; i < poses.size(); i += 10) visp_poses.push_back(poses[i]);
  visp.render(visp_poses[0], k, I);
  const double visp_s = bench::median(
      time_frames(visp_poses, [&](const Eigen::Isometry3d& T) { visp.render(T, k, I); }));

  // The simulator's PNG of each frame (hibre-sim's camera_format png) and
  // the trackers' decoding of it.
  std::vector<double> encode_s, decode_s;
  double bytes = 0;
  std::vector<uint8_t> scratch;
  for (const auto& T : poses) {
    renderer.render(scene, T, k, plain, img);
    const auto t0 = Clock::now();
    const std::vector<uint8_t> png = image_codec::encode_png(img.data.data(), img.width, img.height);
    const auto t1 = Clock::now();
    image_codec::decode_gray(image_codec::kPng, png.data(), png.size(), img.width, img.height, scratch);
    encode_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    decode_s.push_back(std::chrono::duration<double>(Clock::now() - t1).count());
    bytes += static_cast<double>(png.size()) / static_cast<double>(poses.size());
  }

  report.add({"camera frames/s 640x480 (typical room)", 1.0 / hibre_s, "frames/s", 1.0 / visp_s,
              "vpImageSimulator", "ratio > 1 (faster than ViSP); several hundred"});
  report.add({"camera frame time 640x480 (median)", hibre_s * 1e6, "us", visp_s * 1e6,
              "vpImageSimulator", "ratio < 1"});
  report.add({"camera frame PNG encoding (median)", bench::median(encode_s) * 1e6, "us", std::nullopt, "", ""});
  report.add({"camera frame PNG decoding (median)", bench::median(decode_s) * 1e6, "us", std::nullopt, "", ""});
  report.add({"camera frame PNG size", bytes / 1e3, "kB", std::nullopt, "", "<< 300 kB (raw)"});
  report.add({"camera frames/s with blur 1 px + noise 3", 1.0 / degraded_s, "frames/s", std::nullopt,
              "", ""});
}

}  // namespace hibre::render
