// Noise, blur, input validation and the zero-copy image views.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "render/image_views.hpp"
#include "render/render.hpp"
#include "render/scene_builders.hpp"

namespace hibre::render {
namespace {

Scene flat_wall() {  // seen from (0, 0, 5) along +x: every pixel on the wall
  Scene s;
  WallFace w;
  w.p0 = {3, 10};
  w.p1 = {3, -10};
  w.height = 20;
  w.gray = 128;
  s.walls.push_back(w);
  return s;
}

TEST(Noise, SeededGaussianWithTheRequestedSigma) {
  const Scene s = flat_wall();
  const Intrinsics k;
  const Eigen::Isometry3d T = camera_looking({0, 0, 5}, 0);
  RenderOptions o;
  o.noise_sigma = 6;
  o.noise_seed = 42;
  Image8 a, b, c;
  render(s, T, k, o, a);
  render(s, T, k, o, b);
  o.noise_seed = 43;
  render(s, T, k, o, c);
  EXPECT_EQ(a.data, b.data);
  EXPECT_NE(a.data, c.data);
  double sum = 0, sum2 = 0;
  for (uint8_t p : a.data) {
    sum += p - 128.0;
    sum2 += (p - 128.0) * (p - 128.0);
  }
  const double n = static_cast<double>(a.data.size());
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n), 6.0, 0.1);  // rounding adds 1/12 variance: ~0.007 on sigma
  // Shape: P(|round(N)| <= m) = erf((m + 0.5) / (sigma sqrt 2)).
  for (const int m : {0, 3, 6, 12}) {
    int inside = 0;
    for (uint8_t p : a.data) inside += std::abs(p - 128) <= m;
    EXPECT_NEAR(inside / n, std::erf((m + 0.5) / (6 * std::sqrt(2.0))), 0.004) << "m = " << m;
  }
  // Independence of neighbours (4 samples share one 64-bit draw).
  double corr = 0;
  for (size_t i = 0; i + 1 < a.data.size(); ++i) corr += (a.data[i] - 128.0) * (a.data[i + 1] - 128.0);
  EXPECT_NEAR(corr / (n - 1) / 36.0, 0.0, 0.01);
}

TEST(Blur, IsOpenCvGaussianBlurOfTheSharpFrame) {
  const Scene s = typical_room();
  const Intrinsics k;
  const Eigen::Isometry3d T = camera_looking({5, 3, 1}, 0.05);
  Image8 sharp, blurred;
  render(s, T, k, RenderOptions{}, sharp);
  RenderOptions o;
  o.blur_sigma = 1.5;
  render(s, T, k, o, blurred);
  cv::Mat expected;
  cv::GaussianBlur(as_mat(sharp), expected, cv::Size(0, 0), 1.5);
  EXPECT_EQ(cv::norm(expected, as_mat(blurred), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(as_mat(sharp), as_mat(blurred), cv::NORM_INF), 20.0);
}

TEST(Validation, BadInputNamesTheField) {
  const Intrinsics k;
  Image8 img;
  auto message = [&](Scene s, Intrinsics kk, RenderOptions o, Eigen::Isometry3d T) -> std::string {
    try {
      render(s, T, kk, o, img);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Scene s = typical_room();
  s.plates[0].dots[2].radius = -1;
  EXPECT_NE(message(s, k, {}, T).find("scene.plates[0].dots[2].radius"), std::string::npos);
  s = typical_room();
  s.cylinders[1].centre.x() = NAN;
  EXPECT_NE(message(s, k, {}, T).find("scene.cylinders[1].centre.x"), std::string::npos);
  s = typical_room();
  s.walls[3].height = 0;
  EXPECT_NE(message(s, k, {}, T).find("scene.walls[3].height"), std::string::npos);
  Intrinsics bad = k;
  bad.px = 0;
  EXPECT_NE(message(Scene{}, bad, {}, T).find("intrinsics.px"), std::string::npos);
  bad = k;
  bad.width = -3;
  EXPECT_NE(message(Scene{}, bad, {}, T).find("intrinsics.width"), std::string::npos);
  RenderOptions o;
  o.near_plane = 0;
  EXPECT_NE(message(Scene{}, k, o, T).find("options.near_plane"), std::string::npos);
  o = {};
  o.dot_supersampling = 0;
  EXPECT_NE(message(Scene{}, k, o, T).find("options.dot_supersampling"), std::string::npos);
  Eigen::Isometry3d nan_pose = T;
  nan_pose.translation().z() = NAN;
  EXPECT_NE(message(Scene{}, k, {}, nan_pose).find("world_T_camera"), std::string::npos);
  Eigen::Isometry3d scaled = T;
  scaled.linear() *= 2;
  EXPECT_NE(message(Scene{}, k, {}, scaled).find("rotation"), std::string::npos);
}

TEST(ImageViews, ShareThePixels) {
  Image8 img(64, 48, 7);
  cv::Mat m = as_mat(img);
  EXPECT_EQ(m.data, img.data.data());
  EXPECT_EQ(m.cols, 64);
  EXPECT_EQ(m.rows, 48);
  vpImage<unsigned char> I = as_vpimage(img);
  EXPECT_EQ(I.bitmap, img.data.data());
  EXPECT_EQ(I.getWidth(), 64u);
  EXPECT_EQ(I.getHeight(), 48u);
  I[3][5] = 99;  // row 3, column 5
  EXPECT_EQ(img.at(5, 3), 99);
  EXPECT_EQ(m.at<uint8_t>(3, 5), 99);
  EXPECT_THROW(img.resize(-1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace hibre::render
