#include "shared/camera_frame.hpp"

#include "image_codec/image_codec.hpp"

namespace hibre::shared {

std::string frame_problem(const hibre::image_t& image, int expected_width, int expected_height) {
  const std::string dims = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width <= 0 || image.height <= 0 || image.width > image_codec::kMaxSide ||
      image.height > image_codec::kMaxSide)
    return "frame dimensions " + dims + " are not usable";
  if ((expected_width > 0 && image.width != expected_width) ||
      (expected_height > 0 && image.height != expected_height))
    return "frame is " + dims + ", expected " + std::to_string(expected_width) + "x" +
           std::to_string(expected_height) + " (parameters image_width, image_height)";
  return "";
}

CameraFrame read_camera_frame(const hibre::image_t& image, int expected_width, int expected_height,
                              std::vector<uint8_t>& scratch) {
  CameraFrame f;
  f.problem = frame_problem(image, expected_width, expected_height);
  if (!f.problem.empty()) return f;
  const image_codec::Gray gray =
      image_codec::decode_gray(image.format, image.data.data(), image.data.size(), image.width, image.height, scratch);
  if (gray.pixels == nullptr) {
    f.problem = gray.problem;
    return f;
  }
  f.view = image_codec::GrayView(gray.pixels, image.width, image.height);
  return f;
}

}  // namespace hibre::shared
