#include "recognition/local_features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "core/angles.h"
#include "core/error.h"
#include "core/opencv_bridge.h"
#include "recognition/grif.h"
#include "recognition/internal/extractor_input.h"

namespace semloc::recognition {
namespace internal {

void CheckExtractorInput(const ImageRgb8& rgb, const Image<std::uint8_t>* mask) {
  if (rgb.channels != 3) {
    throw InputError("feature extraction: image has " + std::to_string(rgb.channels) +
                     " channels; expected 3 (RGB)");
  }
  if (mask != nullptr &&
      (mask->width != rgb.width || mask->height != rgb.height || mask->channels != 1)) {
    throw InputError("feature extraction: mask is " + std::to_string(mask->width) + "x" +
                     std::to_string(mask->height) + "x" + std::to_string(mask->channels) +
                     "; expected one channel of the image's " + std::to_string(rgb.width) + "x" +
                     std::to_string(rgb.height));
  }
}

bool OnMask(const Image<std::uint8_t>& mask, float x, float y) {
  const int u = static_cast<int>(std::floor(x));
  const int v = static_cast<int>(std::floor(y));
  return u >= 0 && v >= 0 && u < mask.width && v < mask.height && mask.at(u, v) != 0;
}

}  // namespace internal

namespace {

// cv::SIFT with OpenCV's defaults. Keypoints are sorted before description: OpenCV finds them
// in parallel, and their order would otherwise depend on the thread schedule.
class SiftExtractor : public FeatureExtractor {
 public:
  ExtractorKind kind() const override { return ExtractorKind::kSift; }
  int dim() const override { return 128; }

  LocalFeatures Extract(const ImageRgb8& rgb, const Image<std::uint8_t>* mask) const override {
    internal::CheckExtractorInput(rgb, mask);
    LocalFeatures features;
    features.dim = dim();
    if (std::min(rgb.width, rgb.height) < 8) return features;
    cv::Mat grey;
    cv::cvtColor(cv_bridge::AsMat(rgb), grey, cv::COLOR_RGB2GRAY);
    cv::Mat cv_mask;
    if (mask != nullptr) cv_mask = cv_bridge::AsMat(*mask);
    const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
    std::vector<cv::KeyPoint> keypoints;
    sift->detect(grey, keypoints, cv_mask);
    std::sort(keypoints.begin(), keypoints.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
      return std::tie(a.octave, a.pt.y, a.pt.x, a.size, a.angle, a.response) <
             std::tie(b.octave, b.pt.y, b.pt.x, b.size, b.angle, b.response);
    });
    cv::Mat descriptors;
    sift->compute(grey, keypoints, descriptors);
    for (int i = 0; i < static_cast<int>(keypoints.size()); ++i) {
      const cv::KeyPoint& k = keypoints[i];
      // OpenCV's pixel centres are at integers; semloc's at integers + 0.5.
      features.poses.push_back({k.pt.x + 0.5f, k.pt.y + 0.5f, 0.5f * k.size,
                                static_cast<float>(WrapAngle(DegToRad(k.angle)))});
      cv::Mat row = descriptors.row(i);
      cv::normalize(row, row);
      features.descriptors.insert(features.descriptors.end(), row.ptr<float>(),
                                  row.ptr<float>() + dim());
    }
    return features;
  }
};

}  // namespace

void LocalFeatures::Append(const LocalFeatures& other, int i) {
  poses.push_back(other.poses[i]);
  descriptors.insert(descriptors.end(), other.descriptor(i), other.descriptor(i) + dim);
}

std::string ToString(ExtractorKind kind) { return kind == ExtractorKind::kGrif ? "grif" : "sift"; }

ExtractorKind ParseExtractorKind(const std::string& text, const std::string& key) {
  if (text == "grif") return ExtractorKind::kGrif;
  if (text == "sift") return ExtractorKind::kSift;
  throw InputError(Problem{.key = key, .value = text, .expected = "grif or sift"});
}

std::unique_ptr<FeatureExtractor> MakeExtractor(ExtractorKind kind) {
  if (kind == ExtractorKind::kGrif) return std::make_unique<GrifExtractor>();
  return std::make_unique<SiftExtractor>();
}

}  // namespace semloc::recognition
