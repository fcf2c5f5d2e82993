#include "detection/internal/soft_templates.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace semloc::detection::internal {
namespace {

ImageRgb8 CropToBlocks(const ImageRgb8& image, int block) {
  const int w = image.width / block * block;
  const int h = image.height / block * block;
  const int u0 = (image.width - w) / 2;
  const int v0 = (image.height - h) / 2;
  ImageRgb8 out(w, h, image.channels);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < image.channels; ++c) out.at(u, v, c) = image.at(u0 + u, v0 + v, c);
    }
  }
  return out;
}

// Per block of a block-cropped mask: 1 if at least `min_coverage` of its pixels are non-zero.
std::vector<char> UsedBlocks(const ImageRgb8& mask, int block, double min_coverage) {
  const int wb = mask.width / block, hb = mask.height / block;
  std::vector<char> used(static_cast<size_t>(wb) * hb, 0);
  for (int by = 0; by < hb; ++by) {
    for (int bx = 0; bx < wb; ++bx) {
      int covered = 0;
      for (int v = by * block; v < (by + 1) * block; ++v)
        for (int u = bx * block; u < (bx + 1) * block; ++u) covered += mask.at(u, v) != 0;
      used[static_cast<size_t>(by) * wb + bx] = covered >= min_coverage * block * block;
    }
  }
  return used;
}

// Zeroes the histograms of blocks that do not take part, so they add nothing to eq. 3's Corr.
void KeepUsedBlocks(const std::vector<char>& used, BlockHistograms& h) {
  for (size_t i = 0; i < used.size(); ++i) {
    if (used[i]) continue;
    std::fill_n(h.values.begin() + i * h.num_bins, h.num_bins, 0.0f);
  }
}

// The terms of eq. 3 for one template variant, per feature, in the order of their feature rows
// (ty, then bin) so neighbours share a row; marks the HQC colours they use.
std::array<std::vector<Entry>, 2> EntriesOf(const PreparedTemplate& t, size_t v,
                                            std::vector<char>& colour_used) {
  std::array<std::vector<Entry>, 2> entries;
  for (int feature = 0; feature < 2; ++feature) {
    const BlockHistograms& h = feature == 0 ? t.hoge[v] : t.hqc[v];
    for (int ty = 0; ty < h.height_blocks; ++ty) {
      for (int bin = 0; bin < h.num_bins; ++bin) {
        for (int tx = 0; tx < h.width_blocks; ++tx) {
          const float value = h.at(tx, ty, bin);
          if (!(value > 0.0f)) continue;
          // 1 / b_T of eq. 3 folded into the weight.
          entries[feature].push_back(
              {bin, ty, tx, static_cast<float>(std::sqrt(value) / t.used_blocks)});
          if (feature == 1) colour_used[bin] = 1;
        }
      }
    }
  }
  return entries;
}

// Where the template's placements at the level land on the base grid, and its terms; fits is
// false (and nothing else set) if it does not fit the level, as it then adds nothing to the
// maximum over scales.
TemplateLevel PlaceTemplate(const PreparedTemplate& t, const LevelSize& base, const LevelSize& size,
                            double height_ratio, std::vector<char>& colour_used) {
  TemplateLevel tl;
  const std::vector<int> rows =
      PlacementRows(base.height_blocks, height_ratio, size.height_blocks, t.height_blocks);
  tl.fits = t.width_blocks <= size.width_blocks &&
            std::any_of(rows.begin(), rows.end(), [](int r) { return r >= 0; });
  if (!tl.fits) return tl;
  tl.columns = PlacementColumns(base.width_blocks, size.width_blocks, t.width_blocks);
  if (size.width_blocks == base.width_blocks) {
    tl.rotation = tl.columns[0];
    for (int x = 0; x < base.width_blocks; ++x) {
      if (tl.columns[x] != (x + tl.rotation) % base.width_blocks) tl.rotation = -1;
    }
  }
  tl.row_start.assign(size.height_blocks + 1, 0);
  for (int r : rows) {
    if (r >= 0) ++tl.row_start[r + 1];
  }
  for (int y = 0; y < size.height_blocks; ++y) tl.row_start[y + 1] += tl.row_start[y];
  tl.base_rows.resize(tl.row_start.back());
  std::vector<int> next(tl.row_start.begin(), tl.row_start.end() - 1);
  for (int y = 0; y < static_cast<int>(rows.size()); ++y) {
    if (rows[y] >= 0) tl.base_rows[next[rows[y]]++] = y;
  }
  for (size_t v = 0; v < t.hoge.size(); ++v) tl.entries.push_back(EntriesOf(t, v, colour_used));
  return tl;
}

// Gives the used HQC colours consecutive planes and the others the last one, and renumbers the
// HQC terms from colours to planes.
void NumberHqcPlanes(const std::vector<char>& colour_used, Level& level) {
  level.plane_of_colour.assign(colour_used.size(), 0);
  for (size_t c = 0; c < colour_used.size(); ++c) {
    if (colour_used[c])
      level.plane_of_colour[c] = static_cast<std::uint16_t>(level.num_hqc_planes++);
  }
  for (size_t c = 0; c < colour_used.size(); ++c) {
    if (!colour_used[c])
      level.plane_of_colour[c] = static_cast<std::uint16_t>(level.num_hqc_planes);
  }
  for (TemplateLevel& tl : level.templates) {
    for (auto& entries : tl.entries) {
      for (Entry& e : entries[1]) e.plane = level.plane_of_colour[e.plane];
    }
  }
}

}  // namespace

std::vector<Problem> TemplateProblems(const std::vector<SoftTemplate>& templates, int block_px,
                                      const PanoramaCamera& camera) {
  const int block = block_px;
  std::vector<Problem> problems;
  for (const SoftTemplate& t : templates) {
    const std::string key = "template '" + t.class_name + "'";
    const ImageRgb8& im = t.image;
    if (im.empty() || im.width < 1 || im.height < 1) {
      problems.push_back({.key = key, .value = "empty image", .expected = "expected pixels"});
    } else if (im.channels != 3) {
      problems.push_back({.key = key,
                          .value = std::to_string(im.channels) + " channel(s)",
                          .expected = "expected an 8-bit image with 3 channels (R, G, B)"});
    } else if (im.width < block || im.height < block) {
      problems.push_back(
          {.key = key,
           .value = std::to_string(im.width) + "x" + std::to_string(im.height) + " px",
           .expected = "expected at least one block, " + std::to_string(block) + "x" +
                       std::to_string(block) + " px"});
    } else if (!t.mask.empty() &&
               (t.mask.width != im.width || t.mask.height != im.height || t.mask.channels != 1)) {
      problems.push_back(
          {.key = key + " mask",
           .value = std::to_string(t.mask.width) + "x" + std::to_string(t.mask.height) + "x" +
                    std::to_string(t.mask.channels),
           .expected = "expected one channel of the image's " + std::to_string(im.width) + "x" +
                       std::to_string(im.height) + " px"});
    } else if (im.width > camera.width || im.height > camera.height) {
      problems.push_back(
          {.key = key,
           .value = std::to_string(im.width) + "x" + std::to_string(im.height) + " px",
           .expected = "expected at most the panorama's " + std::to_string(camera.width) + "x" +
                       std::to_string(camera.height) + " px"});
    }
    if (t.band && !(t.band->min_elevation <= t.band->max_elevation &&
                    std::isfinite(t.band->min_elevation) && std::isfinite(t.band->max_elevation))) {
      problems.push_back({.key = key + " band",
                          .value = std::to_string(t.band->min_elevation) + ".." +
                                   std::to_string(t.band->max_elevation),
                          .expected = "expected finite elevations (radians) with min <= max"});
    }
  }
  return problems;
}

PreparedTemplate PrepareTemplate(const SoftTemplate& t, const SoftDetectorOptions& options) {
  const int block = options.block_px;
  PreparedTemplate prepared;
  prepared.class_name = t.class_name;
  prepared.class_id = t.class_id;
  const ImageRgb8 cropped = CropToBlocks(t.image, block);
  const ImageRgb8 cropped_mask =
      t.mask.empty() ? ImageRgb8(cropped.width, cropped.height, 1, 1) : CropToBlocks(t.mask, block);
  std::vector<ImageRgb8> variants = {cropped}, masks = {cropped_mask};
  if (options.match_mirrored) {
    variants.push_back(MirrorImage(cropped));
    masks.push_back(MirrorImage(cropped_mask));
  }
  for (size_t v = 0; v < variants.size(); ++v) {
    const ImageF32 rgb = ToFloatRgb(variants[v], "template '" + t.class_name + "'");
    // A template is a crop, not a panorama: its borders are mirrored, never wrapped.
    prepared.hoge.push_back(ComputeHoge(GreyOf(rgb), options.hoge(), false));
    prepared.hqc.push_back(ComputeHqc(rgb, options.hqc()));
    const std::vector<char> used = UsedBlocks(masks[v], block, options.min_mask_coverage);
    KeepUsedBlocks(used, prepared.hoge.back());
    KeepUsedBlocks(used, prepared.hqc.back());
    prepared.used_blocks = static_cast<int>(std::count(used.begin(), used.end(), 1));
  }
  if (prepared.used_blocks == 0) {
    throw InputError(Problem{.key = "template '" + t.class_name + "' mask",
                             .expected = "expected at least one block " +
                                         std::to_string(options.min_mask_coverage) +
                                         " covered by the object"});
  }
  prepared.width_blocks = prepared.hoge[0].width_blocks;
  prepared.height_blocks = prepared.hoge[0].height_blocks;
  return prepared;
}

Level PlanLevel(double scale, const PanoramaCamera& camera, const LevelSize& base,
                const std::vector<PreparedTemplate>& templates,
                const SoftDetectorOptions& options) {
  const int block = options.block_px;
  const int k = options.hqc_levels_per_channel;
  Level level;
  level.size = PyramidLevelSize(camera.width, camera.height, scale, block);
  level.is_input_size =
      level.size.width_px == camera.width && level.size.height_px == camera.height;
  level.shrinks =
      AreaResizer::Shrinks(camera.width, camera.height, level.size.width_px, level.size.height_px);
  if (level.shrinks && !level.is_input_size) {
    level.resizer =
        AreaResizer(camera.width, camera.height, 3, level.size.width_px, level.size.height_px);
  }
  const double height_ratio = static_cast<double>(level.size.height_px) / base.height_px;
  std::vector<char> colour_used(static_cast<size_t>(k) * k * k, 0);
  for (const PreparedTemplate& t : templates) {
    TemplateLevel tl = PlaceTemplate(t, base, level.size, height_ratio, colour_used);
    if (tl.fits) {
      level.any_fits = true;
      level.ring_rows = std::max(level.ring_rows, t.height_blocks);
      level.pad = std::max(level.pad, t.width_blocks - 1);
    }
    level.templates.push_back(std::move(tl));
  }
  NumberHqcPlanes(colour_used, level);
  return level;
}

std::vector<char> RowsInBand(const ElevationBand& band, const PanoramaCamera& camera,
                             const LevelSize& base, int block_px) {
  const double row_px = static_cast<double>(camera.height) / base.height_px * block_px;
  std::vector<char> in_band(base.height_blocks);
  for (int y = 0; y < base.height_blocks; ++y) {
    const double elevation = camera.ElevationOfY((y + 0.5) * row_px);
    in_band[y] = elevation >= band.min_elevation && elevation <= band.max_elevation;
  }
  return in_band;
}

}  // namespace semloc::detection::internal
