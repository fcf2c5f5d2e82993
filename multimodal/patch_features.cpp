#include "multimodal/patch_features.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/simd_clones.h"
#include "multimodal/internal/correlation.h"
#include "multimodal/internal/grid_responses.h"

namespace semloc::multimodal {

std::string PatchDictionary::Validate() const {
  std::ostringstream out;
  if (window_width < 1 || window_height < 1) {
    out << "PatchDictionary window " << window_width << "x" << window_height
        << ": must be >= 1 x 1\n";
  }
  if (mask_size < 1 || mask_size % 2 == 0) {
    out << "PatchDictionary.mask_size = " << mask_size << ": must be odd and >= 1\n";
  }
  for (size_t i = 0; i < patches.size(); ++i) {
    const PatchFeature& p = patches[i];
    if (p.patch.empty() || p.patch.channels != 1 || p.offset_x < 0 || p.offset_y < 0 ||
        p.offset_x + p.patch.width > window_width || p.offset_y + p.patch.height > window_height) {
      out << "PatchDictionary.patches[" << i << "]: a " << p.patch.width << "x" << p.patch.height
          << "x" << p.patch.channels << " patch at (" << p.offset_x << ", " << p.offset_y
          << "): must be one channel, non-empty, inside the " << window_width << "x"
          << window_height << " window\n";
    }
  }
  return out.str();
}

PatchChannels MakePatchChannels(const ImageRgb8& rgb) {
  cv::Mat grey, intensity;
  cv::cvtColor(cv_bridge::AsMat(rgb), grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(intensity, CV_32F);
  cv::Mat gh, gv, magnitude;
  cv::Sobel(intensity, gh, CV_32F, 1, 0, 3);
  cv::Sobel(intensity, gv, CV_32F, 0, 1, 3);
  cv::magnitude(gh, gv, magnitude);
  return {cv_bridge::FromMat<float>(intensity), cv_bridge::FromMat<float>(magnitude)};
}

namespace {

// One row of WindowStatistics' inverse norms of w x h windows from the integral image's rows
// above (s0, q0) and below (s1, q1) the windows. Without branches, so that it vectorises; the
// square root and the division round the same in every instruction set.
SEMLOC_SIMD_CLONES
void InverseNormRow(const double* s0, const double* s1, const double* q0, const double* q1, int w,
                    int h, int out_w, float* row) {
  const double n = static_cast<double>(w) * h;
  for (int x = 0; x < out_w; ++x) {
    const double sum = s1[x + w] - s1[x] - s0[x + w] + s0[x];
    const double sqsum = q1[x + w] - q1[x] - q0[x + w] + q0[x];
    const double scatter = sqsum - sum * sum / n;  // sum (I - mean)^2 = n variance.
    const float inverse = static_cast<float>(1.0 / std::sqrt(std::max(scatter, 1e-300)));
    row[x] = scatter < 1e-6 * n ? 0.0f : inverse;
  }
}

}  // namespace

// Sums of every window from the integral images of each channel; per window size the factor
// 1 / sqrt(sum (I - mean)^2) that normalizes the correlation, 0 where the window is flat.
struct WindowStatistics::Impl {
  struct Channel {
    cv::Mat source, sum, sqsum;
    std::map<std::pair<int, int>, cv::Mat> inverse_norms;
  };
  Channel channels[2];

  const cv::Mat& InverseNorm(PatchChannel which, int w, int h) {
    Channel& c = channels[which == PatchChannel::kIntensity ? 0 : 1];
    const auto key = std::make_pair(w, h);
    auto found = c.inverse_norms.find(key);
    if (found != c.inverse_norms.end()) return found->second;
    const int out_w = c.sum.cols - w, out_h = c.sum.rows - h;
    cv::Mat inverse(out_h, out_w, CV_32F);
    for (int y = 0; y < out_h; ++y) {
      InverseNormRow(c.sum.ptr<double>(y), c.sum.ptr<double>(y + h), c.sqsum.ptr<double>(y),
                     c.sqsum.ptr<double>(y + h), w, h, out_w, inverse.ptr<float>(y));
    }
    return c.inverse_norms.emplace(key, std::move(inverse)).first->second;
  }
};

WindowStatistics::WindowStatistics(const PatchChannels& channels)
    : impl_(std::make_unique<Impl>()) {
  const ImageF32* sources[2] = {&channels.intensity, &channels.gradient};
  for (int i = 0; i < 2; ++i) {
    Impl::Channel& c = impl_->channels[i];
    c.source = cv_bridge::AsMat(*sources[i]);
    cv::integral(c.source, c.sum, c.sqsum, CV_64F, CV_64F);
  }
}

WindowStatistics::~WindowStatistics() = default;

namespace {

// sum over the patch of I(x + i, y + j) k(i, j) for every placement, k zero-mean: the NCC's
// numerator (sum (I - mean_I)(g - mean_g) = sum I (g - mean_g)).
cv::Mat Correlate(const cv::Mat& source, const cv::Mat& kernel) {
  CV_Assert(source.type() == CV_32F && kernel.type() == CV_32F && kernel.isContinuous());
  cv::Mat out(source.rows - kernel.rows + 1, source.cols - kernel.cols + 1, CV_32F);
  internal::Correlate(source.ptr<float>(), static_cast<int>(source.step1()), kernel.ptr<float>(),
                      kernel.cols, kernel.rows, out.cols, out.rows, out.ptr<float>(),
                      static_cast<int>(out.step1()));
  return out;
}

// The NCC map of `templ` over the placements in `placements` (the whole map when empty), or its
// absolute value.
cv::Mat Ncc(PatchChannel channel, const cv::Mat& templ, WindowStatistics::Impl& statistics,
            cv::Rect placements = {}, bool absolute = false) {
  const cv::Mat& whole = statistics.channels[channel == PatchChannel::kIntensity ? 0 : 1].source;
  if (placements.empty()) {
    placements = cv::Rect(0, 0, whole.cols - templ.cols + 1, whole.rows - templ.rows + 1);
  }
  cv::Mat zero_mean = templ - cv::mean(templ)[0];
  const double norm = cv::norm(zero_mean);
  if (norm * norm < 1e-6 * templ.total()) {  // a flat patch matches nothing.
    return cv::Mat::zeros(placements.size(), CV_32F);
  }
  const cv::Mat source =
      whole(cv::Rect(placements.x, placements.y, placements.width + templ.cols - 1,
                     placements.height + templ.rows - 1));
  cv::Mat ncc = Correlate(source, zero_mean);
  const cv::Mat inverse = statistics.InverseNorm(channel, templ.cols, templ.rows)(placements);
  const float scale = static_cast<float>(1.0 / norm);
  for (int y = 0; y < ncc.rows; ++y) {
    float* row = ncc.ptr<float>(y);
    const float* inv = inverse.ptr<float>(y);
    // Rounding can leave |NCC| a hair above 1.
    if (absolute) {
      for (int x = 0; x < ncc.cols; ++x) row[x] = std::min(std::abs(row[x] * inv[x] * scale), 1.0f);
    } else {
      for (int x = 0; x < ncc.cols; ++x) row[x] = std::clamp(row[x] * inv[x] * scale, -1.0f, 1.0f);
    }
  }
  return ncc;
}

}  // namespace

ImageF32 NormalizedCrossCorrelation(const ImageF32& image, const ImageF32& patch) {
  if (patch.empty() || patch.width > image.width || patch.height > image.height) {
    throw InputError("NormalizedCrossCorrelation: a " + std::to_string(patch.width) + "x" +
                     std::to_string(patch.height) + " patch on a " + std::to_string(image.width) +
                     "x" + std::to_string(image.height) + " image");
  }
  const PatchChannels channels{image, image};
  WindowStatistics statistics(channels);
  return cv_bridge::FromMat<float>(
      Ncc(PatchChannel::kIntensity, cv_bridge::AsMat(patch), statistics.impl()));
}

namespace internal {

void GridResponses(const PatchFeature& feature, int mask_size, WindowStatistics& statistics,
                   const GridBlock& block, float* out, long window_step, long row_step) {
  const cv::Mat& whole = statistics.impl().channels[0].source;
  const int map_w = whole.cols - feature.patch.width + 1;
  const int map_h = whole.rows - feature.patch.height + 1;
  // v^f at window (x, y) is the max of |NCC| over the mask around the patch's place in that
  // window, (x + offset_x, y + offset_y), always inside the map; outside the map NCC counts as
  // 0. Only the placements within the mask's reach of the block's places are computed.
  const int reach = mask_size / 2;
  const int x0 = block.i0 * block.stride + feature.offset_x;
  const int y0 = block.j0 * block.stride + feature.offset_y;
  const int x1 = (block.i1 - 1) * block.stride + feature.offset_x;
  const int y1 = (block.j1 - 1) * block.stride + feature.offset_y;
  cv::Rect needed =
      cv::Rect(x0 - reach, y0 - reach, x1 - x0 + 2 * reach + 1, y1 - y0 + 2 * reach + 1) &
      cv::Rect(0, 0, map_w, map_h);
  // The correlation sums 64 placements of a row at the cost of 8 (internal::Correlate): a
  // narrower crop is widened within the map, which changes no value.
  if (needed.width < 64) {
    const int wide = std::min(64, map_w);
    needed.x = std::clamp(needed.x - (wide - needed.width) / 2, 0, map_w - wide);
    needed.width = std::max(needed.width, wide);
    needed.width = std::min(needed.width, map_w - needed.x);
  }
  const cv::Mat ncc = Ncc(feature.channel, cv_bridge::AsMat(feature.patch), statistics.impl(),
                          needed, /*absolute=*/true);
  // max over the mask = a grey dilation of |NCC|. Where the crop ends inside the map, no
  // window reads within the mask's reach of its edge; where it is the map's edge, the
  // border's 0 is the map's outside.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(mask_size, mask_size));
  cv::Mat spread;
  cv::dilate(ncc, spread, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  for (int j = block.j0; j < block.j1; ++j) {
    const float* row = spread.ptr<float>(j * block.stride + feature.offset_y - needed.y) +
                       feature.offset_x - needed.x;
    float* dst = out + j * row_step;
    for (int i = block.i0; i < block.i1; ++i) dst[i * window_step] = row[i * block.stride];
  }
}

}  // namespace internal

std::vector<ImageF32> PatchResponses(const PatchChannels& channels,
                                     const PatchDictionary& dictionary,
                                     WindowStatistics* statistics) {
  ThrowIfInvalid(dictionary.Validate());
  const int width = channels.intensity.width, height = channels.intensity.height;
  if (width < dictionary.window_width || height < dictionary.window_height) {
    throw InputError("PatchResponses: a " + std::to_string(width) + "x" + std::to_string(height) +
                     " image is smaller than the " + std::to_string(dictionary.window_width) + "x" +
                     std::to_string(dictionary.window_height) + " window");
  }
  const int out_w = width - dictionary.window_width + 1;
  const int out_h = height - dictionary.window_height + 1;
  std::unique_ptr<WindowStatistics> own;
  if (statistics == nullptr) {
    own = std::make_unique<WindowStatistics>(channels);
    statistics = own.get();
  }
  std::vector<ImageF32> responses;
  const internal::GridBlock every{.stride = 1, .i0 = 0, .j0 = 0, .i1 = out_w, .j1 = out_h};
  for (const PatchFeature& f : dictionary.patches) {
    ImageF32 response(out_w, out_h, 1, 0.0f);
    internal::GridResponses(f, dictionary.mask_size, *statistics, every, response.data.data(), 1,
                            out_w);
    responses.push_back(std::move(response));
  }
  return responses;
}

}  // namespace semloc::multimodal
