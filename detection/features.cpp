#include "detection/features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "core/internal/opencv.h"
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
  const internal::G2Taps taps = internal::MakeG2Taps(options.sigma_px);
  const int r = taps.radius;
  const int block = options.block_px;

  // Separable G2 basis responses (eq. 1's G_2 at orientations 0, pi/4-free basis a, b, c).
  cv::Mat source = semloc::internal::AsMat(grey);
  cv::Mat wide;
  cv::copyMakeBorder(source, wide, 0, 0, r, r,
                     wrap_columns ? cv::BORDER_WRAP : cv::BORDER_REFLECT_101);
  cv::Mat padded;
  cv::copyMakeBorder(wide, padded, r, r, 0, 0, cv::BORDER_REFLECT_101);
  const cv::Mat p(1, 2 * r + 1, CV_32F, const_cast<float*>(taps.p.data()));
  const cv::Mat q(1, 2 * r + 1, CV_32F, const_cast<float*>(taps.q.data()));
  const cv::Mat o(1, 2 * r + 1, CV_32F, const_cast<float*>(taps.o.data()));
  cv::Mat ra, rb, rc;
  cv::sepFilter2D(padded, ra, CV_32F, p, q);
  cv::sepFilter2D(padded, rb, CV_32F, o, o);
  cv::sepFilter2D(padded, rc, CV_32F, q, p);

  BlockHistograms out;
  out.width_blocks = grey.width / block;
  out.height_blocks = grey.height / block;
  const int bins = options.num_orientations + 1;
  out.num_bins = bins;
  out.values.assign(static_cast<size_t>(out.width_blocks) * out.height_blocks * bins, 0.0f);

  // Eq. 1 summed over a block, for all orientations at once: the steered response is
  // r_t = al a + be b + ga c, so sum r_t^2 is a quadratic form in the six block sums of the
  // products of the basis responses (exact, and 6 instead of num_orientations products per pixel).
  const int wb = out.width_blocks;
  std::vector<double> sums(static_cast<size_t>(wb) * 6);
  const std::vector<internal::SteeringWeights> steer =
      internal::SteeringOf(options.num_orientations);
  float lo = grey.data[0], hi = grey.data[0];
  for (float v : grey.data) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double epsilon = internal::HogeEpsilon(taps, options, static_cast<double>(hi) - lo);
  std::vector<double> energy(options.num_orientations);
  for (int by = 0; by < out.height_blocks; ++by) {
    std::fill(sums.begin(), sums.end(), 0.0);
    for (int v = by * block; v < (by + 1) * block; ++v) {
      const float* a = ra.ptr<float>(v + r) + r;
      const float* b = rb.ptr<float>(v + r) + r;
      const float* c = rc.ptr<float>(v + r) + r;
      for (int bx = 0; bx < wb; ++bx) {
        float saa = 0, sbb = 0, scc = 0, sab = 0, sac = 0, sbc = 0;
        for (int u = bx * block; u < (bx + 1) * block; ++u) {
          saa += a[u] * a[u];
          sbb += b[u] * b[u];
          scc += c[u] * c[u];
          sab += a[u] * b[u];
          sac += a[u] * c[u];
          sbc += b[u] * c[u];
        }
        double* s = &sums[static_cast<size_t>(bx) * 6];
        s[0] += saa, s[1] += sbb, s[2] += scc, s[3] += sab, s[4] += sac, s[5] += sbc;
      }
    }
    for (int bx = 0; bx < wb; ++bx) {
      const double* s = &sums[static_cast<size_t>(bx) * 6];
      double total = 0.0;
      for (int t = 0; t < options.num_orientations; ++t) {
        const auto& w = steer[t];
        const double e = w.a * w.a * s[0] + w.b * w.b * s[1] + w.c * w.c * s[2] +
                         2.0 * (w.a * w.b * s[3] + w.a * w.c * s[4] + w.b * w.c * s[5]);
        energy[t] = std::max(0.0, e);
        total += energy[t];
      }
      float* h = &out.values[(static_cast<size_t>(by) * wb + bx) * bins];
      const double denominator = epsilon + total;  // eq. 2.
      // epsilon is 0 only for a constant image, whose energies are rounding noise.
      if (epsilon > 0.0) {
        for (int t = 0; t < options.num_orientations; ++t) h[t] = energy[t] / denominator;
        h[bins - 1] = epsilon / denominator;
      } else {
        h[bins - 1] = 1.0f;  // a constant image: no structure at all.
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
  for (int v = 0; v < out.height_blocks * block; ++v) {
    const float* row = &rgb.data[static_cast<size_t>(v) * rgb.width * 3];
    float* hist_row = &out.values[static_cast<size_t>(v / block) * out.width_blocks * out.num_bins];
    for (int u = 0; u < out.width_blocks * block; ++u) {
      const int index = internal::ColourIndex(row[3 * u], row[3 * u + 1], row[3 * u + 2], k);
      hist_row[(u / block) * out.num_bins + index] += per_pixel;
    }
  }
  return out;
}

}  // namespace semloc::detection
