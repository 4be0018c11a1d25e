#pragma once
// Zero-copy views of an Image8 as cv::Mat and vpImage<unsigned char>. A view
// does not own the pixels: it is valid while the Image8 lives and is not
// resized.
#include <opencv2/core/mat.hpp>
#include <visp3/core/vpImage.h>

#include "render/image8.hpp"

namespace hibre::render {

inline cv::Mat as_mat(Image8& img) { return cv::Mat(img.height, img.width, CV_8UC1, img.data.data()); }

// Read-only by contract: OpenCV has no const Mat header over const memory.
inline cv::Mat as_mat(const Image8& img) {
  return cv::Mat(img.height, img.width, CV_8UC1, const_cast<uint8_t*>(img.data.data()));
}

// vpImage's (array, h, w, copyData=false) constructor makes a non-owning
// image; C++17's guaranteed copy elision keeps it non-owning on return.
// Do not copy the result (vpImage's copy constructor copies the pixels).
inline vpImage<unsigned char> as_vpimage(Image8& img) {
  return vpImage<unsigned char>(img.data.data(), static_cast<unsigned int>(img.height),
                                static_cast<unsigned int>(img.width), false);
}

}  // namespace hibre::render
