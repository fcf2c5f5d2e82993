#pragma once

// The soft detector's templates as it correlates them (seed 000 eq. 3), for detection/*.cpp
// only: each template's block histograms, and per pyramid level where its placements land on
// the base block grid and the terms of its correlation sum.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/panorama_camera.h"
#include "detection/features.h"
#include "detection/internal/geometry.h"
#include "detection/soft_detector.h"

namespace semloc::detection::internal {

// Eq. 3's correlation is evaluated directly on the block grid, not through DFTs: a template is a
// few dozen blocks, so each level row of Corr is a short sum of shifted feature rows,
// sum over the template's blocks (tx, ty) and bins of sqrt(h_T) * sqrt(h_I)(x + tx, y + ty),
// which vectorises along x. One Entry is one term of that sum.
struct Entry {
  int plane = 0;  // HOGE bin, or HQC plane of the level (Level::plane_of_colour).
  int ty = 0, tx = 0;
  float weight = 0.0f;  // sqrt(h_T) of that block and bin, > 0.
};

struct PreparedTemplate {
  std::string class_name;
  int class_id = 0;
  int width_blocks = 0;
  int height_blocks = 0;
  int used_blocks = 0;                // b_T of eq. 3: blocks that take part (see SoftTemplate).
  std::vector<BlockHistograms> hoge;  // per variant.
  std::vector<BlockHistograms> hqc;
};

// One template (both variants) at one pyramid level.
struct TemplateLevel {
  bool fits = false;         // it fits the level's width and some base row places it.
  std::vector<int> columns;  // internal::PlacementColumns.
  int rotation = -1;         // >= 0: columns[x] = (x + rotation) % width, the same grid.
  // The base rows placed at level row y: base_rows[row_start[y] .. row_start[y + 1]).
  std::vector<int> row_start, base_rows;
  std::vector<std::array<std::vector<Entry>, 2>> entries;  // [variant][0 HOGE, 1 HQC].
};

struct Level {
  internal::LevelSize size;
  bool is_input_size = false;     // level pixels are the panorama's own.
  bool shrinks = false;           // else (and not the input size) grown by internal::ResizeArea.
  internal::AreaResizer resizer;  // when shrinking.
  bool any_fits = false;
  // HQC colour -> feature plane of the level; colours no template uses share the last plane,
  // num_hqc_planes, which is counted but never correlated.
  std::vector<std::uint16_t> plane_of_colour;
  int num_hqc_planes = 0;
  int ring_rows = 0;  // tallest fitting template (blocks): feature rows held at once.
  int pad = 0;        // widest fitting template - 1: columns repeated past the seam.
  std::vector<TemplateLevel> templates;
};

// Every reason a template cannot be used with block_px blocks on panoramas of `camera`'s size
// (see the SoftDetector constructor), keyed by its class name; empty if all can.
std::vector<Problem> TemplateProblems(const std::vector<SoftTemplate>& templates, int block_px,
                                      const PanoramaCamera& camera);

// The template's block histograms (and its mirror's if options.match_mirrored), with the
// blocks its mask leaves out zeroed. The template must have passed TemplateProblems. Throws
// InputError if the mask leaves no block.
PreparedTemplate PrepareTemplate(const SoftTemplate& t, const SoftDetectorOptions& options);

// Pyramid level `scale` of panoramas of `camera`'s size, whose level-1 block grid is `base`,
// for the prepared templates.
Level PlanLevel(double scale, const PanoramaCamera& camera, const LevelSize& base,
                const std::vector<PreparedTemplate>& templates, const SoftDetectorOptions& options);

// Per base block row: 1 if its centre elevation lies in `band` (bounds included).
std::vector<char> RowsInBand(const ElevationBand& band, const PanoramaCamera& camera,
                             const LevelSize& base, int block_px);

}  // namespace semloc::detection::internal
