#pragma once

// For harness/*.cpp only: how sr-eval scores a dense depth image against the rendered truth.

#include <opencv2/core.hpp>

#include "core/image.h"
#include "core/scene_representation.h"
#include "depth/super_resolution.h"

namespace semloc::harness::internal {

// Running sums of depth errors (metres).
struct ErrorSums {
  double sum_squared = 0.0;
  double sum_absolute = 0.0;
  long count = 0;

  void Add(double error) {
    sum_squared += error * error;
    sum_absolute += std::abs(error);
    ++count;
  }
  void Merge(const ErrorSums& other) {
    sum_squared += other.sum_squared;
    sum_absolute += other.sum_absolute;
    count += other.count;
  }
  double Rmse() const;  // NaN if empty.
  double Mae() const;   // NaN if empty.
};

// Where a view is scored (CV_8U masks, 255 = in, the image's size).
struct ScoringMasks {
  cv::Mat scored;  // finite true depth inside the convex hull of the input's pixels.
  cv::Mat edge;    // scored and within edge_radius_px of a true depth edge.
  cv::Mat planar;  // scored, off edges, and on a planar true surface.
};

struct MaskOptions {
  double edge_jump_m = 0.05;
  double edge_jump_fraction = 0.02;
  int edge_radius_px = 2;
  int normal_radius_px = 4;  // the neighbourhood the normals are estimated over.
  double planar_tolerance_m = 0.002;
};

ScoringMasks MakeScoringMasks(const ImageF32& truth_depth_m, const SceneRepresentation& truth,
                              const depth::SparseDepth& input, const MaskOptions& options);

// estimate - truth over `mask`; pixels where the estimate is not finite count as errors of
// their true depth (a method must fill every pixel it is scored on).
ErrorSums DepthErrors(const ImageF32& estimate, const ImageF32& truth, const cv::Mat& mask);
// estimate - measured depth at every point of `held_out`.
ErrorSums HeldOutErrors(const ImageF32& estimate, const depth::SparseDepth& held_out);

struct NormalErrors {
  double median_deg = 0.0;
  double under_10_pct = 0.0;
  double planar_median_deg = 0.0;
};

// Angles between `normals` and `truth` (unit vectors, NaN where none) over the masks; a pixel
// with a true normal but none estimated counts as 90 degrees.
NormalErrors CompareNormals(const ImageF32& normals, const ImageF32& truth, const cv::Mat& scored,
                            const cv::Mat& planar);

}  // namespace semloc::harness::internal
