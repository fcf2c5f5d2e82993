#pragma once

#include <string>

#include "recognition/local_features.h"

namespace semloc::recognition {

// G-RIF, the generalized robust invariant feature of seed 001 sec. 4.2: convex parts at
// scale-space extrema of the difference of Gaussians (part size at the scale where the DoG
// response peaks) and corner parts at Harris maxima (size at the characteristic DoG scale of the
// corner), a dominant orientation from Gaussian-weighted steerable first-derivative filters, and a
// descriptor of 21 localized histograms x (4 edge-orientation + 1 edge-density + 4 hue) = 189
// values. The paper defers details to its reference [21]; every default below that it does not
// give is semloc's choice, named as such (docs/recognition.md).
struct GrifOptions {
  // Scale space (semloc's choices, SIFT's usual values).
  double base_sigma = 1.6;      // > 0: blur of each octave's first level, octave pixels.
  int intervals = 3;            // >= 1: DoG levels per octave.
  int min_octave_side_px = 12;  // >= 8: stop when an octave's shorter side drops below it.
  bool upsample = true;         // double the image first (seed 001's object crops are small).
  // Convex parts: |DoG| >= contrast_threshold (grey in [0, 1]) and principal-curvature ratio
  // below edge_ratio (blobs, not edges).
  double contrast_threshold = 0.012;  // > 0.
  double edge_ratio = 10.0;           // > 1.
  // Corner parts: Harris response (k = harris_k) at a 3x3 maximum and at least
  // harris_relative_threshold x the octave level's largest response.
  double harris_k = 0.04;                   // in (0, 0.25).
  double harris_relative_threshold = 0.02;  // in (0, 1].
  bool corner_parts = true;
  // Descriptor: the support is a disc of support_radius x part size; 21 regions: a centre disc
  // (radius 1/4), 8 sectors of the ring 1/4..1/2 and 12 sectors of the ring 1/2..1.
  double support_radius = 6.0;  // > 0, in part sizes.
  double hue_weight = 0.5;      // >= 0: the hue block's share of the descriptor's length.
  double min_saturation = 0.1;  // [0, 1): greyer pixels vote no hue.

  // Every violated constraint, one per line ("GrifOptions.intervals = 0: must be >= 1"), or "".
  std::string Validate() const;
};

// The G-RIF extractor. Throws InputError listing every violation of options.Validate().
class GrifExtractor : public FeatureExtractor {
 public:
  static constexpr int kRegions = 21;
  static constexpr int kBinsPerRegion = 9;  // 4 edge orientations, 1 edge density, 4 hues.

  explicit GrifExtractor(const GrifOptions& options = {});

  ExtractorKind kind() const override { return ExtractorKind::kGrif; }
  int dim() const override { return kRegions * kBinsPerRegion; }
  LocalFeatures Extract(const ImageRgb8& rgb, const Image<std::uint8_t>* mask) const override;

  const GrifOptions& options() const { return options_; }

 private:
  GrifOptions options_;
};

}  // namespace semloc::recognition
