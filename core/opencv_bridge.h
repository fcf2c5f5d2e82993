#pragma once

// For .cpp files only (any module's): views of semloc::Image as cv::Mat without copying, so
// OpenCV stays out of public headers.

#include <opencv2/core.hpp>

#include "core/image.h"

namespace semloc::cv_bridge {

template <typename T>
constexpr int CvDepth() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return CV_8U;
  if constexpr (std::is_same_v<T, std::uint16_t>) return CV_16U;
  if constexpr (std::is_same_v<T, float>) return CV_32F;
  if constexpr (std::is_same_v<T, std::int32_t>) return CV_32S;
}

// A cv::Mat header over the image's pixels; valid while `image` lives and is not resized.
template <typename T>
cv::Mat AsMat(Image<T>& image) {
  return cv::Mat(image.height, image.width, CV_MAKETYPE(CvDepth<T>(), image.channels),
                 image.data.data());
}
template <typename T>
const cv::Mat AsMat(const Image<T>& image) {
  return cv::Mat(image.height, image.width, CV_MAKETYPE(CvDepth<T>(), image.channels),
                 const_cast<T*>(image.data.data()));
}

// Copies a continuous or strided cv::Mat of matching depth into a new Image.
template <typename T>
Image<T> FromMat(const cv::Mat& mat) {
  Image<T> image(mat.cols, mat.rows, mat.channels());
  cv::Mat view = AsMat(image);
  mat.copyTo(view);
  return image;
}

}  // namespace semloc::cv_bridge
