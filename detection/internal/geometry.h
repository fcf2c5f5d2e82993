#pragma once

// Bookkeeping shared by the fast detector and the reference implementation in
// tests/detection: the image pyramid (I^s of seed 000 eq. 3) and where each pyramid level's
// template placements land on the base block grid. Not part of eq. 1-4 themselves; both
// implementations use these so that they see bit-identical pyramid images (HQC quantisation is
// discontinuous, so a 1e-6 difference in a resampled pixel could move it to another colour).

#include <cstddef>  // core/image.h uses size_t without including it.
#include <vector>

#include "core/image.h"

namespace semloc::detection::internal {

// Size of pyramid level `scale` of a width x height panorama: the width is rounded to a whole
// number of blocks (so the level still wraps seamlessly), the height to the nearest pixel.
struct LevelSize {
  int width_px = 0;
  int height_px = 0;
  int width_blocks = 0;   // width_px / block_px.
  int height_blocks = 0;  // floor(height_px / block_px).
};
LevelSize PyramidLevelSize(int width_px, int height_px, double scale, int block_px);

// Area-averaging resampling (cv::resize INTER_AREA) of an interleaved float image. Output pixel
// footprints tile the input exactly, so no border handling is involved and the panorama's seam
// needs none. Returns a copy when the size is unchanged.
ImageF32 ResizeArea(const ImageF32& image, int width_px, int height_px);

// For each base-grid column X (0 .. base_width_blocks - 1), the left block column of the template
// placement at a level of level_width_blocks whose centre is nearest to the centre of X, wrapped
// into [0, level_width_blocks). template_width_blocks is the template's width in blocks.
std::vector<int> PlacementColumns(int base_width_blocks, int level_width_blocks,
                                  int template_width_blocks);
// The same for rows, without wrapping: -1 where the placement would leave the level.
std::vector<int> PlacementRows(int base_height_blocks, double level_over_base_height,
                               int level_height_blocks, int template_height_blocks);

}  // namespace semloc::detection::internal
