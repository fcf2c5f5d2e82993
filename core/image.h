#pragma once

#include <cassert>
#include <cstdint>
#include <vector>

namespace semloc {

// A dense, row-major, interleaved image owned by value. Invariant:
// data.size() == width * height * channels. Kept free of OpenCV so public headers stay light;
// core/opencv_bridge.h wraps one as a cv::Mat without copying, inside .cpp files.
template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<T> data;

  Image() = default;
  Image(int width_px, int height_px, int num_channels, T fill = T{})
      : width(width_px),
        height(height_px),
        channels(num_channels),
        data(static_cast<size_t>(width_px) * height_px * num_channels, fill) {}

  bool empty() const { return data.empty(); }
  T& at(int u, int v, int c = 0) {
    assert(u >= 0 && u < width && v >= 0 && v < height && c >= 0 && c < channels);
    return data[(static_cast<size_t>(v) * width + u) * channels + c];
  }
  const T& at(int u, int v, int c = 0) const {
    assert(u >= 0 && u < width && v >= 0 && v < height && c >= 0 && c < channels);
    return data[(static_cast<size_t>(v) * width + u) * channels + c];
  }
  bool operator==(const Image& other) const = default;
};

using ImageRgb8 = Image<std::uint8_t>;  // 3 channels, R G B order.
using ImageF32 = Image<float>;
using ImageU16 = Image<std::uint16_t>;

}  // namespace semloc
