#pragma once

// A plain, loop-by-loop implementation of seed 000 eq. 1-4, the oracle for the fast
// SoftDetector: direct 2D convolution with each of the 8 steered filters (no separable basis, no
// block-sum quadratic form), direct spatial correlation (no DFT), in double precision. It shares
// with the fast detector only the pyramid bookkeeping of detection/internal/geometry.h (tested on
// its own) so that both quantise bit-identical pyramid images. It reads SoftTemplate::mask and
// SoftTemplate::band literally (masked-out blocks zeroed, b_T their complement).

#include <cstddef>  // core/image.h uses size_t without including it.
#include <vector>

#include "core/image.h"
#include "core/panorama_camera.h"
#include "detection/soft_detector.h"

namespace semloc::detection::reference {

struct Histograms {
  int width_blocks = 0;
  int height_blocks = 0;
  int num_bins = 0;
  std::vector<double> values;  // (by * width_blocks + bx) * num_bins + bin.
  double at(int bx, int by, int bin) const {
    return values[(static_cast<size_t>(by) * width_blocks + bx) * num_bins + bin];
  }
};

Histograms Hoge(const ImageF32& grey, const HogeOptions& options, bool wrap_columns);
Histograms Hqc(const ImageF32& rgb, const HqcOptions& options);

struct ClassResult {
  std::vector<double> heatmap;  // base grid, row-major, as ClassHeatmaps::heatmap.
  int width_blocks = 0;
  int height_blocks = 0;
  std::vector<double> bearing;  // BearingHeatmap values.
};

std::vector<ClassResult> Detect(const ImageRgb8& rgb, const PanoramaCamera& camera,
                                const std::vector<SoftTemplate>& templates,
                                const SoftDetectorOptions& options);

}  // namespace semloc::detection::reference
