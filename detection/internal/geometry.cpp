#include "detection/internal/geometry.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/opencv_bridge.h"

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
  std::vector<std::vector<float>> weights(out);
  for (int i = 0; i < out; ++i) {
    const long long lo = static_cast<long long>(i) * in, hi = lo + in;
    taps.first.push_back(static_cast<int>(lo / out));
    for (long long u = lo / out; u * out < hi && u < in; ++u) {
      const long long overlap = std::min(hi, (u + 1) * out) - std::max(lo, u * out);
      weights[i].push_back(static_cast<float>(static_cast<double>(std::max(overlap, 0LL)) / in));
    }
    taps.count.push_back(static_cast<int>(weights[i].size()));
    taps.most = std::max(taps.most, taps.count.back());
  }
  for (int i = 0; i < out; ++i) {
    // Keep every tap inside the image, so the padding taps read real (finite) inputs: near the
    // end the footprint starts `shift` taps in.
    const int shift = std::max(0, taps.first[i] + taps.most - in);
    taps.first[i] -= shift;
    weights[i].insert(weights[i].begin(), shift, 0.0f);
    weights[i].resize(taps.most, 0.0f);
    taps.weights.insert(taps.weights.end(), weights[i].begin(), weights[i].end());
  }
  return taps;
}

AreaResizer::AreaResizer(int in_width, int in_height, int channels, int out_width, int out_height)
    : in_width_(in_width),
      channels_(channels),
      out_width_(out_width),
      x_(MakeTaps(in_width, out_width)),
      y_(MakeTaps(in_height, out_height)) {}

namespace {

// Compiled for AVX2 without FMA as well as for baseline x86-64: no FMA means no contraction, so
// every version gives the same bits (the detector and the reference must see the same levels).
// A build may define SEMLOC_NO_FMA_CLONES itself (tests/detection/isa_bits: one ISA per binary).
#ifndef SEMLOC_NO_FMA_CLONES
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SEMLOC_NO_FMA_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SEMLOC_NO_FMA_CLONES
#endif
#endif

// scratch = sum over taps k of weights[k] * rows[k] (n values), in tap order.
template <typename T>
[[gnu::always_inline]] inline void VerticalSumOf(const T* const* rows, const float* weights,
                                                 int taps, int n, float* __restrict scratch) {
  const T* __restrict r0 = rows[0];
  const float w0 = weights[0];
  if (taps >= 2) {
    const T* __restrict r1 = rows[1];
    const float w1 = weights[1];
    for (int i = 0; i < n; ++i) {
      scratch[i] = w0 * static_cast<float>(r0[i]) + w1 * static_cast<float>(r1[i]);
    }
  } else {
    for (int i = 0; i < n; ++i) scratch[i] = w0 * static_cast<float>(r0[i]);
  }
  for (int k = 2; k < taps; ++k) {
    const T* __restrict r = rows[k];
    const float w = weights[k];
    for (int i = 0; i < n; ++i) scratch[i] += w * static_cast<float>(r[i]);
  }
}
SEMLOC_NO_FMA_CLONES void VerticalSum(const std::uint8_t* const* rows, const float* weights,
                                      int taps, int n, float* scratch) {
  VerticalSumOf(rows, weights, taps, n, scratch);
}
SEMLOC_NO_FMA_CLONES void VerticalSum(const float* const* rows, const float* weights, int taps,
                                      int n, float* scratch) {
  VerticalSumOf(rows, weights, taps, n, scratch);
}

// out[x * C + c] = sum over taps k of weights[x * most + k] * in[(first[x] + k) * C + c].
template <int C, int kMost>
[[gnu::always_inline]] inline void HorizontalSumOf(const float* __restrict in, const int* first,
                                                   const float* weights, int most, int n,
                                                   float* __restrict out) {
  const int taps = kMost > 0 ? kMost : most;
  for (int x = 0; x < n; ++x) {
    const float* w = weights + static_cast<size_t>(x) * taps;
    const float* p = in + static_cast<size_t>(first[x]) * C;
    for (int c = 0; c < C; ++c) {
      float sum = w[0] * p[c];
      for (int k = 1; k < taps; ++k) sum += w[k] * p[k * C + c];
      out[x * C + c] = sum;
    }
  }
}
SEMLOC_NO_FMA_CLONES void HorizontalSum(const float* in, int channels, const int* first,
                                        const float* weights, int most, int n, float* out) {
  if (channels == 3 && most == 2) return HorizontalSumOf<3, 2>(in, first, weights, most, n, out);
  if (channels == 3 && most == 3) return HorizontalSumOf<3, 3>(in, first, weights, most, n, out);
  if (channels == 3) return HorizontalSumOf<3, 0>(in, first, weights, most, n, out);
  if (channels == 1) return HorizontalSumOf<1, 0>(in, first, weights, most, n, out);
  for (int c = 0; c < channels; ++c) {
    for (int x = 0; x < n; ++x) {
      const float* w = weights + static_cast<size_t>(x) * most;
      const float* p = in + static_cast<size_t>(first[x]) * channels + c;
      float sum = w[0] * p[0];
      for (int k = 1; k < most; ++k) sum += w[k] * p[k * channels];
      out[x * channels + c] = sum;
    }
  }
}

}  // namespace

template <typename T>
void AreaResizer::RowOf(const T* image, int y, float* scratch, float* out) const {
  const int n = in_width_ * channels_;
  const T* rows[64];
  const int taps = std::min(y_.most, 64);
  for (int k = 0; k < taps; ++k) rows[k] = image + static_cast<size_t>(y_.first[y] + k) * n;
  if (taps == y_.most) {
    VerticalSum(rows, &y_.weights[static_cast<size_t>(y) * y_.most], taps, n, scratch);
  } else {
    // Footprints over 64 rows (shrinking by more than 63): the same sums, in the same order.
    std::vector<const T*> all(y_.most);
    for (int k = 0; k < y_.most; ++k) all[k] = image + static_cast<size_t>(y_.first[y] + k) * n;
    VerticalSum(all.data(), &y_.weights[static_cast<size_t>(y) * y_.most], y_.most, n, scratch);
  }
  HorizontalSum(scratch, channels_, x_.first.data(), x_.weights.data(), x_.most, out_width_, out);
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
  cv::Mat view = cv_bridge::AsMat(out);
  cv::resize(cv_bridge::AsMat(source), view, cv::Size(width_px, height_px), 0, 0,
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
