#include "multimodal/patch_features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "core/opencv_bridge.h"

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

ImageF32 NormalizedCrossCorrelation(const ImageF32& image, const ImageF32& patch) {
  if (patch.empty() || patch.width > image.width || patch.height > image.height) {
    throw InputError("NormalizedCrossCorrelation: a " + std::to_string(patch.width) + "x" +
                     std::to_string(patch.height) + " patch on a " + std::to_string(image.width) +
                     "x" + std::to_string(image.height) + " image");
  }
  const cv::Mat source = cv_bridge::AsMat(image), templ = cv_bridge::AsMat(patch);
  cv::Mat ncc;
  cv::matchTemplate(source, templ, ncc, cv::TM_CCOEFF_NORMED);
  // OpenCV's value where the image window is flat is implementation-defined; ours is 0. The
  // window variance from box sums of I and I^2 (as matchTemplate itself computes it).
  cv::Mat mean, mean_sq, squared;
  cv::multiply(source, source, squared);
  const cv::Size size(patch.width, patch.height);
  cv::boxFilter(source, mean, CV_64F, size, cv::Point(0, 0), true, cv::BORDER_CONSTANT);
  cv::boxFilter(squared, mean_sq, CV_64F, size, cv::Point(0, 0), true, cv::BORDER_CONSTANT);
  cv::Scalar patch_mean, patch_std;
  cv::meanStdDev(templ, patch_mean, patch_std);
  const bool flat_patch = patch_std[0] * patch_std[0] < 1e-6;
  for (int y = 0; y < ncc.rows; ++y) {
    float* row = ncc.ptr<float>(y);
    for (int x = 0; x < ncc.cols; ++x) {
      const double m = mean.at<double>(y, x);
      if (flat_patch || mean_sq.at<double>(y, x) - m * m < 1e-6 || !std::isfinite(row[x])) {
        row[x] = 0.0f;
      }
    }
  }
  return cv_bridge::FromMat<float>(ncc);
}

std::vector<ImageF32> PatchResponses(const PatchChannels& channels,
                                     const PatchDictionary& dictionary) {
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
  std::vector<ImageF32> responses;
  for (const PatchFeature& f : dictionary.patches) {
    const ImageF32& image =
        f.channel == PatchChannel::kIntensity ? channels.intensity : channels.gradient;
    const ImageF32 ncc = NormalizedCrossCorrelation(image, f.patch);
    // max over the mask = a grey dilation of |NCC| (outside the map counts as 0).
    cv::Mat magnitude = cv::abs(cv_bridge::AsMat(ncc)), spread;
    cv::dilate(magnitude, spread, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    ImageF32 response(out_w, out_h, 1, 0.0f);
    for (int y = 0; y < out_h; ++y) {
      const int py = y + f.offset_y;
      if (py >= spread.rows) break;
      const float* row = spread.ptr<float>(py);
      for (int x = 0; x < out_w; ++x) {
        const int px = x + f.offset_x;
        if (px >= spread.cols) break;
        response.at(x, y) = row[px];
      }
    }
    responses.push_back(std::move(response));
  }
  return responses;
}

}  // namespace semloc::multimodal
