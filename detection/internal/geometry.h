#pragma once

// Bookkeeping shared by the fast detector and the reference implementation in
// detection/reference: the image pyramid (I^s of seed 000 eq. 3) and where each pyramid level's
// template placements land on the base block grid. Not part of eq. 1-4 themselves; both
// implementations use these so that they see bit-identical pyramid images (HQC quantisation is
// discontinuous, so a 1e-6 difference in a resampled pixel could move it to another colour).

#include <cstddef>  // core/image.h uses size_t without including it.
#include <cstdint>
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

// Area-averaging resampling of an interleaved image. Output pixel footprints tile the input
// exactly, so no border handling is involved and the panorama's seam needs none. Shrinking (no
// axis grows) is AreaResizer's exact area average; growing falls back to cv::resize INTER_AREA.
// Returns a copy (as float) when the size is unchanged. The 8-bit overload gives bit for bit
// the float overload's result on the image converted to float.
ImageF32 ResizeArea(const ImageF32& image, int width_px, int height_px);
ImageF32 ResizeArea(const ImageRgb8& image, int width_px, int height_px);

// The shrinking case of ResizeArea one output row at a time, so the detector never holds a
// resampled pyramid level: output pixel x covers input [x, x + 1) * in / out per axis, each input
// pixel weighted by its overlap (computed in integers, so exact tilings give exact zeros). Sums
// run in a fixed order without FMA contraction: same input values, same bits. Input values must
// be finite (zero weights pad the footprints).
class AreaResizer {
 public:
  AreaResizer() = default;
  // Requires 1 <= out_width <= in_width and 1 <= out_height <= in_height.
  AreaResizer(int in_width, int in_height, int channels, int out_width, int out_height);
  static bool Shrinks(int in_width, int in_height, int out_width, int out_height) {
    return out_width >= 1 && out_height >= 1 && out_width <= in_width && out_height <= in_height;
  }
  // Output row y of the row-major image into `out` (out_width * channels floats); `scratch`
  // holds in_width * channels floats.
  void Row(const float* image, int y, float* scratch, float* out) const;
  void Row(const std::uint8_t* image, int y, float* scratch, float* out) const;

 private:
  // Per output index: the first input index and `most` weights (the overlaps of inputs first,
  // first + 1, ...; zero past the footprint, with their inputs clamped into the image).
  struct Taps {
    int most = 0;
    std::vector<int> first;
    std::vector<float> weights;  // [output * most + tap].
    std::vector<int> count;      // non-zero taps per output.
  };
  static Taps MakeTaps(int in, int out);
  template <typename T>
  void RowOf(const T* image, int y, float* scratch, float* out) const;

  int in_width_ = 0, channels_ = 0, out_width_ = 0;
  Taps x_, y_;
};

// For each base-grid column X (0 .. base_width_blocks - 1), the left block column of the template
// placement at a level of level_width_blocks whose centre is nearest to the centre of X, wrapped
// into [0, level_width_blocks). template_width_blocks is the template's width in blocks.
std::vector<int> PlacementColumns(int base_width_blocks, int level_width_blocks,
                                  int template_width_blocks);
// The same for rows, without wrapping: -1 where the placement would leave the level.
std::vector<int> PlacementRows(int base_height_blocks, double level_over_base_height,
                               int level_height_blocks, int template_height_blocks);

}  // namespace semloc::detection::internal
