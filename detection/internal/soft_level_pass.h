#pragma once

// The soft detector's pass over one pyramid level (seed 000 eq. 1-3), for detection/*.cpp only:
// the level's pixels row by row from the panorama, HOGE and HQC feature rows into rings holding
// only the tallest template's rows, and eq. 3 of every template row by row, folded into maxima
// over levels on the base block grid. Its hot loops are per-ISA clones (filters.h).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "detection/internal/filters.h"
#include "detection/internal/soft_templates.h"

namespace semloc::detection::internal {

// Scratch of Detect, reused between calls (SoftDetector::Workspace).
struct DetectBuffers {
  std::vector<float> grey;              // the level's grey image.
  std::vector<std::uint16_t> colour;    // the level's HQC plane per pixel (rows of whole blocks).
  std::vector<float> rgb_row, scratch;  // one resampled row and the resampler's scratch.
  std::vector<float> planar;            // one row as R, G, B rows.
  std::vector<float> histograms;        // one block row of HOGE histograms.
  std::vector<std::uint8_t> counts;     // one block's HQC counts per plane...
  std::vector<int> touched;             // ...and the planes it has.
  std::array<std::vector<float>, 2> rings;  // [feature][plane][ring row][column], sqrt(h_I).
  std::vector<float> correlation;           // one level row of eq. 3.
  std::vector<const float*> rows;           // one Entry list's feature rows...
  std::vector<float> weights;               // ...and weights.
  std::vector<int> slot_of;                 // ring slot per template row.
  std::vector<float> maxima;  // eq. 3 maxima over levels, [template][variant][feature] base grid.
};

// Everything Detect needs about one level, pulled together for DetectLevel.
struct LevelRun {
  const Level& level;
  const std::vector<PreparedTemplate>& templates;
  const ColourQuantiser& quantiser;
  int num_variants = 0;
  int block = 0;
  int base_width = 0;
  size_t base_size = 0;
};

// Eq. 3 of every fitting template variant and feature at the level of `rgb` (the panorama, of
// the detector's size), each value clamped to 1 and maxed into ws.maxima, which the caller
// sizes (templates x variants x 2 x base_size) and zeroes before the first level. Grows the
// other buffers of `ws` as needed.
void DetectLevel(const LevelRun& run, const ImageRgb8& rgb, HogeRowFilter& hoge, DetectBuffers& ws);

}  // namespace semloc::detection::internal
