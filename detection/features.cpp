#include "detection/features.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "detection/internal/filters.h"

namespace semloc::detection {
namespace {

void CheckImage(const ImageF32& image, int channels, int block_px, const std::string& what) {
  if (image.channels != channels) {
    throw InputError(Problem{.key = what,
                             .value = std::to_string(image.channels) + " channels",
                             .expected = "expected " + std::to_string(channels) + " channel(s)"});
  }
  if (image.width < block_px || image.height < block_px) {
    throw InputError(
        Problem{.key = what,
                .value = std::to_string(image.width) + "x" + std::to_string(image.height) + " px",
                .expected = "expected at least one block of " + std::to_string(block_px) + "x" +
                            std::to_string(block_px) + " px"});
  }
  for (size_t i = 0; i < image.data.size(); ++i) {
    if (!std::isfinite(image.data[i])) {
      const size_t pixel = i / channels;
      std::ostringstream where;
      where << what << " pixel (" << pixel % image.width << ", " << pixel / image.width << ")";
      throw InputError(Problem{.key = where.str(),
                               .value = std::to_string(image.data[i]),
                               .expected = "expected finite pixel values"});
    }
  }
}

}  // namespace

std::string HogeOptions::Validate() const {
  std::ostringstream out;
  if (block_px < 1) out << "HogeOptions.block_px = " << block_px << ": must be >= 1\n";
  if (!(sigma_px >= 0.3 && sigma_px <= 16.0)) {
    out << "HogeOptions.sigma_px = " << sigma_px << ": must be in [0.3, 16] pixels\n";
  }
  if (num_orientations < 1 || num_orientations > 64) {
    out << "HogeOptions.num_orientations = " << num_orientations << ": must be in [1, 64]\n";
  }
  if (!(epsilon_fraction > 0.0 && epsilon_fraction < 1.0)) {
    out << "HogeOptions.epsilon_fraction = " << epsilon_fraction << ": must be in (0, 1)\n";
  }
  return out.str();
}

std::string HqcOptions::Validate() const {
  std::ostringstream out;
  if (block_px < 1) out << "HqcOptions.block_px = " << block_px << ": must be >= 1\n";
  if (levels_per_channel < 2 || levels_per_channel > 16) {
    out << "HqcOptions.levels_per_channel = " << levels_per_channel << ": must be in [2, 16]\n";
  }
  return out.str();
}

ImageF32 GreyOf(const ImageF32& rgb) {
  if (rgb.channels != 3) {
    throw InputError(Problem{.key = "image",
                             .value = std::to_string(rgb.channels) + " channels",
                             .expected = "expected 3 channels (R, G, B)"});
  }
  ImageF32 grey(rgb.width, rgb.height, 1);
  const size_t n = grey.data.size();
  for (size_t i = 0; i < n; ++i) {
    grey.data[i] =
        0.299f * rgb.data[3 * i] + 0.587f * rgb.data[3 * i + 1] + 0.114f * rgb.data[3 * i + 2];
  }
  return grey;
}

ImageF32 ToFloatRgb(const ImageRgb8& rgb, const std::string& what) {
  if (rgb.empty() || rgb.width < 1 || rgb.height < 1) {
    throw InputError(Problem{.key = what, .value = "empty image", .expected = "expected pixels"});
  }
  if (rgb.channels != 3) {
    throw InputError(Problem{.key = what,
                             .value = std::to_string(rgb.channels) + " channel(s)",
                             .expected = "expected an 8-bit image with 3 channels (R, G, B)"});
  }
  ImageF32 out(rgb.width, rgb.height, 3);
  std::transform(rgb.data.begin(), rgb.data.end(), out.data.begin(),
                 [](std::uint8_t v) { return static_cast<float>(v); });
  return out;
}

BlockHistograms ComputeHoge(const ImageF32& grey, const HogeOptions& options, bool wrap_columns) {
  ThrowIfInvalid(options.Validate());
  CheckImage(grey, 1, options.block_px, "HOGE input");
  BlockHistograms out;
  out.width_blocks = grey.width / options.block_px;
  out.height_blocks = grey.height / options.block_px;
  out.num_bins = options.num_orientations + 1;
  out.values.resize(static_cast<size_t>(out.width_blocks) * out.height_blocks * out.num_bins);
  const auto [lo, hi] = std::minmax_element(grey.data.begin(), grey.data.end());
  internal::HogeRowFilter filter(options);
  filter.Start(grey.data.data(), grey.width, grey.height, wrap_columns, *lo, *hi);
  std::vector<float> planar(static_cast<size_t>(out.width_blocks) * out.num_bins);
  for (int by = 0; by < out.height_blocks; ++by) {
    filter.BlockRow(by, planar.data());
    float* row = &out.values[static_cast<size_t>(by) * out.width_blocks * out.num_bins];
    for (int bin = 0; bin < out.num_bins; ++bin) {
      for (int bx = 0; bx < out.width_blocks; ++bx) {
        row[static_cast<size_t>(bx) * out.num_bins + bin] =
            planar[static_cast<size_t>(bin) * out.width_blocks + bx];
      }
    }
  }
  return out;
}

BlockHistograms ComputeHqc(const ImageF32& rgb, const HqcOptions& options) {
  ThrowIfInvalid(options.Validate());
  CheckImage(rgb, 3, options.block_px, "HQC input");
  const int k = options.levels_per_channel;
  const int block = options.block_px;
  BlockHistograms out;
  out.width_blocks = rgb.width / block;
  out.height_blocks = rgb.height / block;
  out.num_bins = k * k * k;
  out.values.assign(static_cast<size_t>(out.width_blocks) * out.height_blocks * out.num_bins, 0.0f);
  const float per_pixel = 1.0f / static_cast<float>(block * block);
  const internal::ColourQuantiser quantiser(k);
  for (int v = 0; v < out.height_blocks * block; ++v) {
    const float* row = &rgb.data[static_cast<size_t>(v) * rgb.width * 3];
    float* hist_row = &out.values[static_cast<size_t>(v / block) * out.width_blocks * out.num_bins];
    for (int u = 0; u < out.width_blocks * block; ++u) {
      const int index = quantiser.Index(row[3 * u], row[3 * u + 1], row[3 * u + 2]);
      hist_row[(u / block) * out.num_bins + index] += per_pixel;
    }
  }
  return out;
}

}  // namespace semloc::detection
