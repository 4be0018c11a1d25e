#pragma once
// A camera frame as the frame readers take it (the dot tracker, the line
// tracker): an image_t checked (usable dimensions, the expected ones) and
// decoded whatever its format (raw gray8 or PNG, libs/image_codec), so that
// both modules refuse the same frames with the same words.
#include <cstdint>
#include <string>
#include <vector>

#include <hibre/image_t.hpp>

#include "image_codec/gray_view.hpp"

namespace hibre::shared {

// The simulator's (and the robot's) camera channel, the frame readers' default.
inline const char* const kCameraChannel = "HIBRE_HW/camera";

// Why an image message cannot be a frame, or "" when it can: non-positive or
// too large dimensions, or (when the expected dimensions are > 0) other
// dimensions than those. Its bytes are checked by their decoder.
std::string frame_problem(const hibre::image_t& image, int expected_width, int expected_height);

struct CameraFrame {
  image_codec::GrayView view;  // valid when problem is empty
  std::string problem;         // what is wrong with the message
};

// Checks and decodes `image`. The view points into the message (gray8) or
// into `scratch` (PNG, reused from frame to frame): it lives as long as both.
CameraFrame read_camera_frame(const hibre::image_t& image, int expected_width, int expected_height,
                              std::vector<uint8_t>& scratch);

}  // namespace hibre::shared
