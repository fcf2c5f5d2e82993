#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/image.h"

namespace semloc::recognition {

// The pose of a local feature ("part", seed 001 sec. 4.1) in image pixels: position of its
// centre (continuous coordinates, pixel (u, v) covers [u, u+1) x [v, v+1)), size (the radius of
// its support region, pixels, > 0) and dominant orientation (radians, [-pi, pi), counter-
// clockwise from the image's +x axis with y down, as OpenCV's keypoint angle).
struct PartPose {
  float x = 0.0f;
  float y = 0.0f;
  float size = 1.0f;
  float orientation = 0.0f;
};

// Local features of one image. Invariant: descriptors.size() == poses.size() * dim; descriptor
// i is descriptors[i * dim, (i + 1) * dim), unit length (L2) for both extractors.
struct LocalFeatures {
  int dim = 0;
  std::vector<PartPose> poses;
  std::vector<float> descriptors;

  int size() const { return static_cast<int>(poses.size()); }
  const float* descriptor(int i) const { return descriptors.data() + static_cast<size_t>(i) * dim; }
  // Appends feature i of `other` (same dim).
  void Append(const LocalFeatures& other, int i);
};

enum class ExtractorKind {
  kGrif,  // G-RIF of seed 001 sec. 4.2 (recognition/grif.h).
  kSift,  // OpenCV's cv::SIFT, the baseline seed 001 compares G-RIF with.
};
std::string ToString(ExtractorKind kind);  // "grif" | "sift".
// Throws InputError naming `key` and the accepted values if `text` is neither.
ExtractorKind ParseExtractorKind(const std::string& text, const std::string& key = "extractor");

// Detects parts and describes them. Deterministic: the same image gives the same features.
class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  virtual ExtractorKind kind() const = 0;
  virtual int dim() const = 0;
  // Features of an RGB image (3 channels). With a mask (1 channel, same size, nonzero = object),
  // only parts whose centre lies on the mask are kept. Throws InputError on a wrong channel count
  // or a mask of another size.
  virtual LocalFeatures Extract(const ImageRgb8& rgb, const Image<std::uint8_t>* mask) const = 0;
};

// The extractor with its defaults (recognition/grif.h, or SIFT with OpenCV's defaults and at
// most 0 = unlimited features).
std::unique_ptr<FeatureExtractor> MakeExtractor(ExtractorKind kind);

}  // namespace semloc::recognition
