#include "multimodal/patch_features.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "multimodal/internal/correlation.h"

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
    const double n = static_cast<double>(w) * h;
    for (int y = 0; y < out_h; ++y) {
      const double *s0 = c.sum.ptr<double>(y), *s1 = c.sum.ptr<double>(y + h);
      const double *q0 = c.sqsum.ptr<double>(y), *q1 = c.sqsum.ptr<double>(y + h);
      float* row = inverse.ptr<float>(y);
      for (int x = 0; x < out_w; ++x) {
        const double sum = s1[x + w] - s1[x] - s0[x + w] + s0[x];
        const double sqsum = q1[x + w] - q1[x] - q0[x + w] + q0[x];
        const double scatter = sqsum - sum * sum / n;  // sum (I - mean)^2 = n variance.
        row[x] = scatter < 1e-6 * n ? 0.0f : static_cast<float>(1.0 / std::sqrt(scatter));
      }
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
    for (int x = 0; x < ncc.cols; ++x) row[x] = std::clamp(row[x] * inv[x] * scale, -1.0f, 1.0f);
    if (absolute) {
      for (int x = 0; x < ncc.cols; ++x) row[x] = std::abs(row[x]);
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
  const cv::Mat kernel = cv::getStructuringElement(
      cv::MORPH_RECT, cv::Size(dictionary.mask_size, dictionary.mask_size));
  std::unique_ptr<WindowStatistics> own;
  if (statistics == nullptr) {
    own = std::make_unique<WindowStatistics>(channels);
    statistics = own.get();
  }
  std::vector<ImageF32> responses;
  const int reach = dictionary.mask_size / 2;
  for (const PatchFeature& f : dictionary.patches) {
    // v^f at window (x, y) is the max of |NCC| over the mask around the patch's place in that
    // window, (x + offset_x, y + offset_y); outside the map NCC counts as 0. Only the placements
    // within the mask's reach of those places are computed: the rest of the map is never read.
    const int map_w = width - f.patch.width + 1, map_h = height - f.patch.height + 1;
    const cv::Rect needed =
        cv::Rect(f.offset_x - reach, f.offset_y - reach, out_w + 2 * reach, out_h + 2 * reach) &
        cv::Rect(0, 0, map_w, map_h);
    ImageF32 response(out_w, out_h, 1, 0.0f);
    if (needed.empty()) {
      responses.push_back(std::move(response));
      continue;
    }
    const cv::Mat ncc =
        Ncc(f.channel, cv_bridge::AsMat(f.patch), statistics->impl(), needed, /*absolute=*/true);
    // max over the mask = a grey dilation of |NCC|. Where the crop ends inside the map, no
    // window reads within the mask's reach of its edge; where it is the map's edge, the
    // border's 0 is the map's outside.
    cv::Mat spread;
    cv::dilate(ncc, spread, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    // Windows whose place is past the map stay 0.
    cv::Mat dst = cv_bridge::AsMat(response);
    const int x0 = f.offset_x - needed.x, y0 = f.offset_y - needed.y;
    const int w = std::min(out_w, spread.cols - x0);
    const int h = std::min(out_h, spread.rows - y0);
    if (w > 0 && h > 0) spread(cv::Rect(x0, y0, w, h)).copyTo(dst(cv::Rect(0, 0, w, h)));
    responses.push_back(std::move(response));
  }
  return responses;
}

}  // namespace semloc::multimodal
