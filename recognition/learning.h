#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/image.h"
#include "recognition/object_database.h"

namespace semloc::recognition {

// One labelled training image: an object cropped from a rendered view and masked by its
// instance mask (seed 001 Table 1, Fig. 13).
struct TrainingView {
  int class_id = 0;          // 1-based.
  int view_id = 0;           // unique per view; the order views are learned in is the vector's.
  ImageRgb8 rgb;             // the crop.
  Image<std::uint8_t> mask;  // 1 channel, same size; nonzero on the object.
  float centre_x = 0.0f;     // the object's centre in the crop (its bearing column), pixels.
  float centre_y = 0.0f;
  // The row of the camera's horizon (elevation 0) in the crop's pixels, which may lie outside
  // it; NaN if unknown (the recognizer then skips its horizon check for this view's CFCM).
  float horizon_y = std::numeric_limits<float>::quiet_NaN();
  // Horizontal distance from the camera to the object's centre, metres; NaN if unknown.
  float range_m = std::numeric_limits<float>::quiet_NaN();
};

// Seed 001 sec. 4.2's sequential view clustering. T1 and T2 are the paper's; the rest are
// semloc's choices (docs/recognition.md).
struct LearningOptions {
  int min_pairs = 5;               // T1: fewer matching pairs start a new CFCM (Case 1).
  double max_mean_error_px = 4.0;  // T2: a larger mean similarity error starts a new CFCM
                                   // that shares the matched entries (Case 2); else Case 3.
  double ratio = 0.8;              // Lowe's ratio test on descriptor distances.
  double fit_threshold_px = 12.0;  // RANSAC inlier distance of the similarity fit.
  // The appearance library has ceil(word_fraction x entries) k-means words; 0.56 is seed 001
  // Table 2's part compression (7,885 / 14,074).
  double word_fraction = 0.56;
  int kmeans_iterations = 10;
  std::uint64_t seed = 1;  // k-means' initial centres.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// Learns CFCMs and the shared appearance library from `views` with `extractor`. The database's
// scene name and class names are left for the caller to fill. Deterministic for a given seed.
// Throws InputError if options are invalid, a view's mask does not fit its image or a class id
// is < 1, and if no view yields a single feature.
ObjectDatabase LearnObjectDatabase(const std::vector<TrainingView>& views,
                                   const FeatureExtractor& extractor,
                                   const LearningOptions& options);

}  // namespace semloc::recognition
