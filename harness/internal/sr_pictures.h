#pragma once

// For harness/*.cpp only: sr-eval's pictures of one view, like seed 002's Fig. 3-4.

#include <filesystem>
#include <opencv2/core.hpp>

#include "core/image.h"
#include "depth/super_resolution.h"

namespace semloc::harness::internal {

struct SrPictureInputs {
  const ImageRgb8* rgb = nullptr;
  const depth::SparseDepth* input = nullptr;     // the laser points the methods saw.
  const depth::SparseDepth* held_out = nullptr;  // the points kept for scoring.
  const ImageF32* truth = nullptr;               // rendered z-depth.
  const ImageF32* initial = nullptr;             // the MRF's start (MrfOptions::start).
  const ImageF32* mrf = nullptr;
  const ImageF32* mrf_normals = nullptr;  // 3 channels, NaN where none.
  const cv::Mat* scored = nullptr;        // CV_8U scoring mask.
};

// Writes <prefix>_image.png (the image with the input points green, held-out points red),
// _truth.png, _initial.png (where the MRF starts) and _mrf.png (depth in one colour scale per view:
// the truth's 1st to 99th percentile, near = red), _error.png (|mrf - truth| from 0 to 10 cm, black
// where not scored) and _normals.png (the MRF's normals, RGB = (n + 1) / 2 in the camera frame).
// Throws std::runtime_error if a file cannot be written.
void WriteSrPictures(const std::filesystem::path& prefix, const SrPictureInputs& in);

}  // namespace semloc::harness::internal
