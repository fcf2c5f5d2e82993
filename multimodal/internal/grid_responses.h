#pragma once

#include "multimodal/patch_features.h"

// Seed 002's patch responses for a block of a sliding-window grid, the one computation behind
// PatchResponses (every window position) and ImageDetector's staged search (some windows).
namespace semloc::multimodal::internal {

// Windows with top-left corners (i * stride, j * stride) for i in [i0, i1), j in [j0, j1).
struct GridBlock {
  int stride = 1;
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
};

// v^f of `feature` (the max over the mask_size x mask_size mask of |NCC|, sec. 4.1) for every
// window of `block` in the image `statistics` was made of, windows of `window_width` x
// `window_height` (each must lie inside the image): out[j * row_step + i * window_step] for
// window (i, j). Only the correlations within the mask's reach of the block's patch places
// are computed; a window's value does not depend on the block it was computed in (the same
// bits).
void GridResponses(const PatchFeature& feature, int mask_size, WindowStatistics& statistics,
                   const GridBlock& block, float* out, long window_step, long row_step);

}  // namespace semloc::multimodal::internal
