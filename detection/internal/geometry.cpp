#include "detection/internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/internal/opencv.h"

namespace semloc::detection::internal {

LevelSize PyramidLevelSize(int width_px, int height_px, double scale, int block_px) {
  LevelSize size;
  size.width_blocks =
      std::max(1, static_cast<int>(std::lround(width_px * scale / static_cast<double>(block_px))));
  size.width_px = size.width_blocks * block_px;
  size.height_px = std::max(1, static_cast<int>(std::lround(height_px * scale)));
  size.height_blocks = size.height_px / block_px;
  return size;
}

AreaResizer::Taps AreaResizer::MakeTaps(int in, int out) {
  // In units of 1 / (in * out): output i covers [i * in, (i + 1) * in), input u [u * out, ...).
  Taps taps;
  for (int i = 0; i < out; ++i) {
    const long long lo = static_cast<long long>(i) * in, hi = lo + in;
    taps.first.push_back(static_cast<int>(lo / out));
    taps.offset.push_back(static_cast<int>(taps.weights.size()));
    int count = 0;
    for (long long u = lo / out; u * out < hi && u < in; ++u) {
      const long long overlap = std::min(hi, (u + 1) * out) - std::max(lo, u * out);
      if (overlap <= 0) continue;  // cannot happen for u >= lo / out, kept for safety.
      taps.weights.push_back(static_cast<float>(static_cast<double>(overlap) / in));
      ++count;
    }
    taps.count.push_back(count);
  }
  return taps;
}

AreaResizer::AreaResizer(int in_width, int in_height, int channels, int out_width, int out_height)
    : in_width_(in_width),
      channels_(channels),
      out_width_(out_width),
      x_(MakeTaps(in_width, out_width)),
      y_(MakeTaps(in_height, out_height)) {}

template <typename T>
void AreaResizer::RowOf(const T* image, int y, float* scratch, float* out) const {
  const int n = in_width_ * channels_;
  const float* wy = &y_.weights[y_.offset[y]];
  for (int k = 0; k < y_.count[y]; ++k) {
    const T* row = image + static_cast<size_t>(y_.first[y] + k) * n;
    const float w = wy[k];
    if (k == 0) {
      for (int i = 0; i < n; ++i) scratch[i] = w * static_cast<float>(row[i]);
    } else {
      for (int i = 0; i < n; ++i) scratch[i] += w * static_cast<float>(row[i]);
    }
  }
  for (int x = 0; x < out_width_; ++x) {
    const float* wx = &x_.weights[x_.offset[x]];
    const float* in = scratch + static_cast<size_t>(x_.first[x]) * channels_;
    for (int c = 0; c < channels_; ++c) {
      float sum = wx[0] * in[c];
      for (int k = 1; k < x_.count[x]; ++k) sum += wx[k] * in[k * channels_ + c];
      out[x * channels_ + c] = sum;
    }
  }
}

void AreaResizer::Row(const float* image, int y, float* scratch, float* out) const {
  RowOf(image, y, scratch, out);
}
void AreaResizer::Row(const std::uint8_t* image, int y, float* scratch, float* out) const {
  RowOf(image, y, scratch, out);
}

namespace {

template <typename T>
ImageF32 ResizeAreaOf(const Image<T>& image, int width_px, int height_px) {
  ImageF32 out(width_px, height_px, image.channels);
  if (image.width == width_px && image.height == height_px) {
    std::copy(image.data.begin(), image.data.end(), out.data.begin());
    return out;
  }
  if (AreaResizer::Shrinks(image.width, image.height, width_px, height_px)) {
    const AreaResizer resizer(image.width, image.height, image.channels, width_px, height_px);
    std::vector<float> scratch(static_cast<size_t>(image.width) * image.channels);
    for (int y = 0; y < height_px; ++y) {
      resizer.Row(image.data.data(), y, scratch.data(),
                  &out.data[static_cast<size_t>(y) * width_px * image.channels]);
    }
    return out;
  }
  ImageF32 source(image.width, image.height, image.channels);
  std::copy(image.data.begin(), image.data.end(), source.data.begin());
  cv::Mat view = semloc::internal::AsMat(out);
  cv::resize(semloc::internal::AsMat(source), view, cv::Size(width_px, height_px), 0, 0,
             cv::INTER_AREA);
  return out;
}

}  // namespace

ImageF32 ResizeArea(const ImageF32& image, int width_px, int height_px) {
  return ResizeAreaOf(image, width_px, height_px);
}
ImageF32 ResizeArea(const ImageRgb8& image, int width_px, int height_px) {
  return ResizeAreaOf(image, width_px, height_px);
}

std::vector<int> PlacementColumns(int base_width_blocks, int level_width_blocks,
                                  int template_width_blocks) {
  const double ratio = static_cast<double>(level_width_blocks) / base_width_blocks;
  std::vector<int> columns(base_width_blocks);
  for (int x = 0; x < base_width_blocks; ++x) {
    const double left = (x + 0.5) * ratio - 0.5 * template_width_blocks;
    int bx = static_cast<int>(std::floor(left + 0.5)) % level_width_blocks;
    if (bx < 0) bx += level_width_blocks;
    columns[x] = bx;
  }
  return columns;
}

std::vector<int> PlacementRows(int base_height_blocks, double level_over_base_height,
                               int level_height_blocks, int template_height_blocks) {
  std::vector<int> rows(base_height_blocks);
  for (int y = 0; y < base_height_blocks; ++y) {
    const double top = (y + 0.5) * level_over_base_height - 0.5 * template_height_blocks;
    const int by = static_cast<int>(std::floor(top + 0.5));
    rows[y] = (by < 0 || by + template_height_blocks > level_height_blocks) ? -1 : by;
  }
  return rows;
}

}  // namespace semloc::detection::internal
