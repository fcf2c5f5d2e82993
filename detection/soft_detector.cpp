#include "detection/soft_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <opencv2/core.hpp>
#include <sstream>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/angles.h"
#include "core/error.h"
#include "detection/internal/filters.h"
#include "detection/internal/geometry.h"

namespace semloc::detection {
namespace {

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

// acc[x] = sum over i of weights[i] * rows[i][x], x < n: the inner loop of eq. 3, four terms per
// pass over the row so the accumulator is loaded and stored once per four.
SEMLOC_SIMD_CLONES
void AccumulateRows(float* __restrict acc, int n, const float* const* rows, const float* weights,
                    int count) {
  int i = 0;
  if (count >= 4) {
    const float* __restrict r0 = rows[0];
    const float* __restrict r1 = rows[1];
    const float* __restrict r2 = rows[2];
    const float* __restrict r3 = rows[3];
    const float w0 = weights[0], w1 = weights[1], w2 = weights[2], w3 = weights[3];
    for (int x = 0; x < n; ++x) acc[x] = w0 * r0[x] + w1 * r1[x] + w2 * r2[x] + w3 * r3[x];
    i = 4;
  } else {
    std::memset(acc, 0, sizeof(float) * n);
  }
  for (; i + 8 <= count; i += 8) {
    const float* __restrict r0 = rows[i];
    const float* __restrict r1 = rows[i + 1];
    const float* __restrict r2 = rows[i + 2];
    const float* __restrict r3 = rows[i + 3];
    const float* __restrict r4 = rows[i + 4];
    const float* __restrict r5 = rows[i + 5];
    const float* __restrict r6 = rows[i + 6];
    const float* __restrict r7 = rows[i + 7];
    const float w0 = weights[i], w1 = weights[i + 1], w2 = weights[i + 2], w3 = weights[i + 3];
    const float w4 = weights[i + 4], w5 = weights[i + 5], w6 = weights[i + 6];
    const float w7 = weights[i + 7];
    for (int x = 0; x < n; ++x) {
      acc[x] += (w0 * r0[x] + w1 * r1[x] + w2 * r2[x] + w3 * r3[x]) +
                (w4 * r4[x] + w5 * r5[x] + w6 * r6[x] + w7 * r7[x]);
    }
  }
  for (; i + 4 <= count; i += 4) {
    const float* __restrict r0 = rows[i];
    const float* __restrict r1 = rows[i + 1];
    const float* __restrict r2 = rows[i + 2];
    const float* __restrict r3 = rows[i + 3];
    const float w0 = weights[i], w1 = weights[i + 1], w2 = weights[i + 2], w3 = weights[i + 3];
    for (int x = 0; x < n; ++x) acc[x] += w0 * r0[x] + w1 * r1[x] + w2 * r2[x] + w3 * r3[x];
  }
  for (; i < count; ++i) {
    const float* __restrict r0 = rows[i];
    const float w0 = weights[i];
    for (int x = 0; x < n; ++x) acc[x] += w0 * r0[x];
  }
}

template <typename T>
void GrowTo(std::vector<T>& buffer, size_t size) {
  if (buffer.size() < size) buffer.resize(size);
}

// Square roots in place. std::sqrt may set errno, which keeps compilers from vectorising it.
void SqrtInPlace(float* values, int n) {
  int i = 0;
#if defined(__SSE2__)
  for (; i + 4 <= n; i += 4) _mm_storeu_ps(values + i, _mm_sqrt_ps(_mm_loadu_ps(values + i)));
#endif
  for (; i < n; ++i) values[i] = std::sqrt(values[i]);
}

// Extends [lo, hi] by n values (none NaN).
void ExtendRange(const float* values, int n, float& lo, float& hi) {
  int i = 0;
#if defined(__SSE2__)
  __m128 l = _mm_set1_ps(lo), h = _mm_set1_ps(hi);
  for (; i + 4 <= n; i += 4) {
    const __m128 x = _mm_loadu_ps(values + i);
    l = _mm_min_ps(l, x);
    h = _mm_max_ps(h, x);
  }
  float ls[4], hs[4];
  _mm_storeu_ps(ls, l);
  _mm_storeu_ps(hs, h);
  for (int k = 0; k < 4; ++k) lo = std::min(lo, ls[k]), hi = std::max(hi, hs[k]);
#endif
  for (; i < n; ++i) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
}

// An interleaved RGB row as three float rows.
template <typename T>
[[gnu::always_inline]] inline void DeinterleaveOf(const T* __restrict rgb, int n,
                                                  float* __restrict r, float* __restrict g,
                                                  float* __restrict b) {
  for (int u = 0; u < n; ++u) {
    r[u] = static_cast<float>(rgb[3 * u]);
    g[u] = static_cast<float>(rgb[3 * u + 1]);
    b[u] = static_cast<float>(rgb[3 * u + 2]);
  }
}
SEMLOC_SIMD_CLONES void Deinterleave(const std::uint8_t* rgb, int n, float* r, float* g, float* b) {
  DeinterleaveOf(rgb, n, r, g, b);
}
SEMLOC_SIMD_CLONES void Deinterleave(const float* rgb, int n, float* r, float* g, float* b) {
  DeinterleaveOf(rgb, n, r, g, b);
}

// GreyOf's grey values of a row.
SEMLOC_SIMD_CLONES
void GreyRow(const float* __restrict r, const float* __restrict g, const float* __restrict b, int n,
             float* __restrict grey) {
  for (int u = 0; u < n; ++u) grey[u] = 0.299f * r[u] + 0.587f * g[u] + 0.114f * b[u];
}

// sqrt(h_I) of HQC (eq. 3) for one block row of B x B blocks into rows[plane * plane_stride + bx]
// for the planes a block has (the others stay as they are): each pixel's count is the number of
// pixels of the block with its plane, found by comparing all pairs (no counters, no branches).
template <int B>
[[gnu::always_inline]] inline void HqcBlockRow(const std::uint16_t* colour, int width,
                                               int width_blocks,
                                               const std::uint16_t* plane_of_colour,
                                               const float* sqrt_of_count, float* rows,
                                               size_t plane_stride) {
  constexpr int kPixels = B * B;
  for (int bx = 0; bx < width_blocks; ++bx) {
    std::uint16_t plane[kPixels];
    for (int v = 0; v < B; ++v) {
      for (int i = 0; i < B; ++i) {
        plane[v * B + i] = plane_of_colour[colour[static_cast<size_t>(v) * width + bx * B + i]];
      }
    }
    std::uint16_t count[kPixels] = {};
    for (int j = 0; j < kPixels; ++j) {
      for (int i = 0; i < kPixels; ++i) count[i] += plane[i] == plane[j];
    }
    for (int i = 0; i < kPixels; ++i) rows[plane[i] * plane_stride + bx] = sqrt_of_count[count[i]];
  }
}

// HqcBlockRow<4> with SSE2: a block's 16 colours are two vectors; pixels of equal colours have
// equal planes (the colours no template has share the never-read last plane, whose values do not
// matter), so raw colours are compared and each pixel's plane is looked up only for its store.
SEMLOC_SIMD_CLONES
void HqcBlockRow4(const std::uint16_t* colour, int width, int width_blocks,
                  const std::uint16_t* plane_of_colour, const float* sqrt_of_count, float* rows,
                  size_t plane_stride) {
#if defined(__SSE2__)
  for (int bx = 0; bx < width_blocks; ++bx) {
    const std::uint16_t* c = colour + bx * 4;
    const auto load = [&](int v) {
      return _mm_loadl_epi64(reinterpret_cast<const __m128i*>(c + static_cast<size_t>(v) * width));
    };
    const __m128i lo = _mm_unpacklo_epi64(load(0), load(1));
    const __m128i hi = _mm_unpacklo_epi64(load(2), load(3));
    alignas(16) std::uint16_t pixel[16];
    _mm_store_si128(reinterpret_cast<__m128i*>(pixel), lo);
    _mm_store_si128(reinterpret_cast<__m128i*>(pixel + 8), hi);
    const __m128i first = _mm_set1_epi16(static_cast<short>(pixel[0]));
    if (_mm_movemask_epi8(_mm_and_si128(_mm_cmpeq_epi16(lo, first), _mm_cmpeq_epi16(hi, first))) ==
        0xFFFF) {
      rows[plane_of_colour[pixel[0]] * plane_stride + bx] = sqrt_of_count[16];  // one colour.
      continue;
    }
    __m128i count_lo = _mm_setzero_si128(), count_hi = _mm_setzero_si128();
    for (int j = 0; j < 16; ++j) {
      const __m128i p = _mm_set1_epi16(static_cast<short>(pixel[j]));
      count_lo = _mm_sub_epi16(count_lo, _mm_cmpeq_epi16(lo, p));  // equal lanes are -1.
      count_hi = _mm_sub_epi16(count_hi, _mm_cmpeq_epi16(hi, p));
    }
    alignas(16) std::uint16_t count[16];
    _mm_store_si128(reinterpret_cast<__m128i*>(count), count_lo);
    _mm_store_si128(reinterpret_cast<__m128i*>(count + 8), count_hi);
    for (int i = 0; i < 16; ++i) {
      rows[plane_of_colour[pixel[i]] * plane_stride + bx] = sqrt_of_count[count[i]];
    }
  }
#else
  HqcBlockRow<4>(colour, width, width_blocks, plane_of_colour, sqrt_of_count, rows, plane_stride);
#endif
}

// The same for any block size, counting runs of one colour along the block's rows.
void HqcBlockRowAnySize(const std::uint16_t* colour, int width, int width_blocks, int block,
                        const std::uint16_t* plane_of_colour, const float* sqrt_of_count,
                        std::uint8_t* counts, int* touched, float* rows, size_t plane_stride) {
  for (int bx = 0; bx < width_blocks; ++bx) {
    int num_touched = 0;
    for (int v = 0; v < block; ++v) {
      const std::uint16_t* c = colour + static_cast<size_t>(v) * width + bx * block;
      int run_colour = c[0], run_length = 1;
      for (int i = 1; i <= block; ++i) {
        if (i < block && c[i] == run_colour) {
          ++run_length;
          continue;
        }
        const int plane = plane_of_colour[run_colour];
        if (counts[plane] == 0) touched[num_touched++] = plane;
        counts[plane] += run_length;
        if (i < block) run_colour = c[i], run_length = 1;
      }
    }
    for (int i = 0; i < num_touched; ++i) {
      rows[touched[i] * plane_stride + bx] = sqrt_of_count[counts[touched[i]]];
      counts[touched[i]] = 0;
    }
  }
}

// maxima row r = max(maxima row r, min(values, 1)) for each listed base row r.
SEMLOC_SIMD_CLONES
void MaxIntoRows(const float* __restrict values, float* maxima, int n, const int* base_rows,
                 int count) {
  for (int i = 0; i < count; ++i) {
    float* __restrict out = maxima + static_cast<size_t>(base_rows[i]) * n;
    for (int x = 0; x < n; ++x) {
      const float value = values[x] < 1.0f ? values[x] : 1.0f;
      out[x] = out[x] < value ? value : out[x];
    }
  }
}

// HQC colour indices (r * k + g) * k + b of a row: each level is the number of the quantiser's
// thresholds at or below the value, so the index is a sum of comparisons.
SEMLOC_SIMD_CLONES
void ColourRow(const float* __restrict r, const float* __restrict g, const float* __restrict b,
               int n, const float* thresholds, int k, std::uint16_t* __restrict colour) {
  for (int u = 0; u < n; ++u) colour[u] = 0;
  const std::uint16_t kr = static_cast<std::uint16_t>(k * k), kg = static_cast<std::uint16_t>(k);
  for (int i = 0; i < k - 1; ++i) {
    const float t = thresholds[i];
    for (int u = 0; u < n; ++u) {
      colour[u] += (r[u] >= t ? kr : 0) + (g[u] >= t ? kg : 0) + (b[u] >= t ? 1 : 0);
    }
  }
}

}  // namespace

HogeOptions SoftDetectorOptions::hoge() const {
  HogeOptions o;
  o.block_px = block_px;
  o.sigma_px = sigma_px;
  o.epsilon_fraction = epsilon_fraction;
  return o;
}

HqcOptions SoftDetectorOptions::hqc() const {
  HqcOptions o;
  o.block_px = block_px;
  o.levels_per_channel = hqc_levels_per_channel;
  return o;
}

std::string SoftDetectorOptions::Validate() const {
  std::ostringstream out;
  out << hoge().Validate() << hqc().Validate();
  // HQC pixel counts per block are kept in 8 bits.
  if (block_px > 15) out << "SoftDetectorOptions.block_px = " << block_px << ": must be <= 15\n";
  if (scales.empty()) out << "SoftDetectorOptions.scales is empty: give at least one scale\n";
  for (size_t i = 0; i < scales.size(); ++i) {
    if (!(scales[i] > 0.0 && scales[i] <= 4.0)) {
      out << "SoftDetectorOptions.scales[" << i << "] = " << scales[i] << ": must be in (0, 4]\n";
    }
  }
  if (num_bins < 1) out << "SoftDetectorOptions.num_bins = " << num_bins << ": must be >= 1\n";
  if (!(min_mask_coverage > 0.0 && min_mask_coverage <= 1.0)) {
    out << "SoftDetectorOptions.min_mask_coverage = " << min_mask_coverage
        << ": must be in (0, 1]\n";
  }
  if (!(band_min_elevation < band_max_elevation)) {
    out << "SoftDetectorOptions.band_min_elevation = " << band_min_elevation
        << ": must be < band_max_elevation = " << band_max_elevation << "\n";
  }
  return out.str();
}

namespace {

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

}  // namespace

struct SoftDetector::Workspace::Buffers : DetectBuffers {
  std::vector<DetectBuffers> others;  // for the second and further threads.
};

SoftDetector::Workspace::Workspace() : buffers_(std::make_unique<Buffers>()) {}
SoftDetector::Workspace::~Workspace() = default;
SoftDetector::Workspace::Workspace(Workspace&&) noexcept = default;
SoftDetector::Workspace& SoftDetector::Workspace::operator=(Workspace&&) noexcept = default;

struct SoftDetector::Impl {
  SoftDetectorOptions options;
  PanoramaCamera camera;
  internal::LevelSize base;
  std::vector<PreparedTemplate> templates;
  std::vector<Level> levels;
  std::vector<std::vector<char>> row_in_band;  // per template, per base row.
  internal::ColourQuantiser quantiser{4};
  // Detect(rgb)'s workspace; a call that finds it taken uses a temporary one.
  std::mutex workspace_mutex;
  Workspace workspace;
};

SoftDetector::SoftDetector(const SoftDetectorOptions& options, std::vector<SoftTemplate> templates,
                           const PanoramaCamera& camera)
    : impl_(std::make_unique<Impl>()) {
  ThrowIfInvalid(options.Validate());
  ThrowIfInvalid(camera.Validate(), "camera");
  impl_->options = options;
  impl_->camera = camera;
  const int block = options.block_px;
  impl_->base = internal::PyramidLevelSize(camera.width, camera.height, 1.0, block);
  if (impl_->base.height_blocks < 1) {
    throw InputError(
        Problem{.key = "camera.height",
                .value = std::to_string(camera.height),
                .expected = "expected at least one block of " + std::to_string(block) + " px"});
  }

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
  if (!problems.empty()) throw InputError(std::move(problems));

  for (const SoftTemplate& t : templates) {
    PreparedTemplate prepared;
    prepared.class_name = t.class_name;
    prepared.class_id = t.class_id;
    const ImageRgb8 cropped = CropToBlocks(t.image, block);
    const ImageRgb8 cropped_mask = t.mask.empty() ? ImageRgb8(cropped.width, cropped.height, 1, 1)
                                                  : CropToBlocks(t.mask, block);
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
    impl_->templates.push_back(std::move(prepared));
  }

  const int k = options.hqc_levels_per_channel;
  impl_->quantiser = internal::ColourQuantiser(k);
  for (double scale : options.scales) {
    Level level;
    level.size = internal::PyramidLevelSize(camera.width, camera.height, scale, block);
    level.is_input_size =
        level.size.width_px == camera.width && level.size.height_px == camera.height;
    level.shrinks = internal::AreaResizer::Shrinks(camera.width, camera.height, level.size.width_px,
                                                   level.size.height_px);
    if (level.shrinks && !level.is_input_size) {
      level.resizer = internal::AreaResizer(camera.width, camera.height, 3, level.size.width_px,
                                            level.size.height_px);
    }
    const double height_ratio = static_cast<double>(level.size.height_px) / impl_->base.height_px;
    std::vector<char> colour_used(static_cast<size_t>(k) * k * k, 0);
    for (const PreparedTemplate& t : impl_->templates) {
      TemplateLevel tl;
      const std::vector<int> rows = internal::PlacementRows(
          impl_->base.height_blocks, height_ratio, level.size.height_blocks, t.height_blocks);
      tl.fits = t.width_blocks <= level.size.width_blocks &&
                std::any_of(rows.begin(), rows.end(), [](int r) { return r >= 0; });
      if (tl.fits) {
        // The template does not fit otherwise: it adds nothing to the maximum over scales.
        tl.columns = internal::PlacementColumns(impl_->base.width_blocks, level.size.width_blocks,
                                                t.width_blocks);
        if (level.size.width_blocks == impl_->base.width_blocks) {
          tl.rotation = tl.columns[0];
          for (int x = 0; x < impl_->base.width_blocks; ++x) {
            if (tl.columns[x] != (x + tl.rotation) % impl_->base.width_blocks) tl.rotation = -1;
          }
        }
        tl.row_start.assign(level.size.height_blocks + 1, 0);
        for (int r : rows) {
          if (r >= 0) ++tl.row_start[r + 1];
        }
        for (int y = 0; y < level.size.height_blocks; ++y) tl.row_start[y + 1] += tl.row_start[y];
        tl.base_rows.resize(tl.row_start.back());
        std::vector<int> next(tl.row_start.begin(), tl.row_start.end() - 1);
        for (int y = 0; y < static_cast<int>(rows.size()); ++y) {
          if (rows[y] >= 0) tl.base_rows[next[rows[y]]++] = y;
        }
        // Terms in the order of their feature rows (ty, then bin), so neighbours share a row.
        for (size_t v = 0; v < t.hoge.size(); ++v) {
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
          tl.entries.push_back(std::move(entries));
        }
        level.any_fits = true;
        level.ring_rows = std::max(level.ring_rows, t.height_blocks);
        level.pad = std::max(level.pad, t.width_blocks - 1);
      }
      level.templates.push_back(std::move(tl));
    }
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
    impl_->levels.push_back(std::move(level));
  }

  const double row_px = static_cast<double>(camera.height) / impl_->base.height_px * block;
  for (const SoftTemplate& t : templates) {
    const ElevationBand band =
        t.band.value_or(ElevationBand{options.band_min_elevation, options.band_max_elevation});
    std::vector<char>& in_band = impl_->row_in_band.emplace_back(impl_->base.height_blocks);
    for (int y = 0; y < impl_->base.height_blocks; ++y) {
      const double elevation = camera.ElevationOfY((y + 0.5) * row_px);
      in_band[y] = elevation >= band.min_elevation && elevation <= band.max_elevation;
    }
  }
}

SoftDetector::~SoftDetector() = default;
SoftDetector::SoftDetector(SoftDetector&&) noexcept = default;
SoftDetector& SoftDetector::operator=(SoftDetector&&) noexcept = default;

const SoftDetectorOptions& SoftDetector::options() const { return impl_->options; }
const PanoramaCamera& SoftDetector::camera() const { return impl_->camera; }

SoftDetection SoftDetector::Detect(const Panorama& panorama) const {
  if (panorama.camera.width != impl_->camera.width ||
      panorama.camera.height != impl_->camera.height) {
    throw InputError(Problem{
        .key = "panorama.camera",
        .value =
            std::to_string(panorama.camera.width) + "x" + std::to_string(panorama.camera.height),
        .expected = "expected the detector's " + std::to_string(impl_->camera.width) + "x" +
                    std::to_string(impl_->camera.height)});
  }
  return Detect(panorama.rgb);
}

SoftDetection SoftDetector::Detect(const ImageRgb8& rgb) const {
  std::unique_lock lock(impl_->workspace_mutex, std::try_to_lock);
  if (lock.owns_lock()) return Detect(rgb, impl_->workspace);
  Workspace temporary;
  return Detect(rgb, temporary);
}

namespace {

// Everything Detect needs about one level, pulled together for DetectLevel.
struct LevelRun {
  const Level& level;
  const std::vector<PreparedTemplate>& templates;
  const internal::ColourQuantiser& quantiser;
  int num_variants = 0;
  int block = 0;
  int base_width = 0;
  size_t base_size = 0;
};

// Grey values (and their range) and HQC colours per pixel of a level, row by row from the
// panorama: its own pixels, a streamed area average, or (growing levels) a resampled copy.
void LevelPixels(const LevelRun& run, const ImageRgb8& rgb, DetectBuffers& ws, float& lo,
                 float& hi) {
  const Level& level = run.level;
  const int w = level.size.width_px, h = level.size.height_px;
  const int block_rows_px = level.size.height_blocks * run.block;
  lo = std::numeric_limits<float>::infinity();
  hi = -lo;
  ImageF32 grown;
  if (!level.is_input_size && !level.shrinks) grown = internal::ResizeArea(rgb, w, h);
  GrowTo(ws.rgb_row, static_cast<size_t>(w) * 3);
  GrowTo(ws.scratch, static_cast<size_t>(rgb.width) * 3);
  GrowTo(ws.planar, static_cast<size_t>(w) * 3);
  float* r = ws.planar.data();
  float* g = r + w;
  float* b = g + w;
  for (int y = 0; y < h; ++y) {
    if (level.is_input_size) {
      Deinterleave(&rgb.data[static_cast<size_t>(y) * w * 3], w, r, g, b);
    } else if (level.shrinks) {
      level.resizer.Row(rgb.data.data(), y, ws.scratch.data(), ws.rgb_row.data());
      Deinterleave(ws.rgb_row.data(), w, r, g, b);
    } else {
      Deinterleave(&grown.data[static_cast<size_t>(y) * w * 3], w, r, g, b);
    }
    float* grey = &ws.grey[static_cast<size_t>(y) * w];
    GreyRow(r, g, b, w, grey);
    ExtendRange(grey, w, lo, hi);
    if (y < block_rows_px) {
      ColourRow(r, g, b, w, run.quantiser.thresholds().data(), run.quantiser.k(),
                &ws.colour[static_cast<size_t>(y) * w]);
    }
  }
}

// Eq. 3 at level row y for every template variant and feature from the feature rows held in the
// rings; maxima over levels into the base grid.
void CorrelateRow(const LevelRun& run, int y, DetectBuffers& ws) {
  const Level& level = run.level;
  const int wb = level.size.width_blocks, ring = level.ring_rows, stride = wb + level.pad;
  int* slot_of = ws.slot_of.data();  // ring slot of level row y + ty.
  for (int ty = 0; ty < ring; ++ty) slot_of[ty] = (y + ty) % ring;
  for (size_t t = 0; t < level.templates.size(); ++t) {
    const TemplateLevel& tl = level.templates[t];
    if (!tl.fits || tl.row_start[y] == tl.row_start[y + 1]) continue;
    for (int v = 0; v < run.num_variants; ++v) {
      for (int feature = 0; feature < 2; ++feature) {
        const std::vector<Entry>& entries = tl.entries[v][feature];
        if (entries.empty()) continue;  // no bin in common: adds nothing to the maximum.
        const float* rings = ws.rings[feature].data();
        for (size_t i = 0; i < entries.size(); ++i) {
          const Entry& e = entries[i];
          ws.rows[i] =
              rings + (static_cast<size_t>(e.plane) * ring + slot_of[e.ty]) * stride + e.tx;
          ws.weights[i] = e.weight;
        }
        // Eq. 3's Corr (terms >= 0; at most 1 but for rounding), then its maxima over levels.
        float* correlation = ws.correlation.data();
        AccumulateRows(correlation, wb, ws.rows.data(), ws.weights.data(),
                       static_cast<int>(entries.size()));
        float* maxima = &ws.maxima[((t * run.num_variants + v) * 2 + feature) * run.base_size];
        if (tl.rotation >= 0) {
          std::copy(correlation, correlation + tl.rotation, correlation + wb);
          MaxIntoRows(correlation + tl.rotation, maxima, run.base_width,
                      &tl.base_rows[0] + tl.row_start[y], tl.row_start[y + 1] - tl.row_start[y]);
        } else {
          for (int i = tl.row_start[y]; i < tl.row_start[y + 1]; ++i) {
            float* out = maxima + static_cast<size_t>(tl.base_rows[i]) * run.base_width;
            for (int x = 0; x < run.base_width; ++x) {
              out[x] = std::max(out[x], std::min(correlation[tl.columns[x]], 1.0f));
            }
          }
        }
      }
    }
  }
}

void DetectLevel(const LevelRun& run, const ImageRgb8& rgb, internal::HogeRowFilter& hoge,
                 DetectBuffers& ws) {
  const Level& level = run.level;
  const int w = level.size.width_px, h = level.size.height_px;
  const int wb = level.size.width_blocks, hb = level.size.height_blocks, block = run.block;
  GrowTo(ws.grey, static_cast<size_t>(w) * h);
  GrowTo(ws.colour, static_cast<size_t>(w) * hb * block);
  float lo = 0.0f, hi = 0.0f;
  LevelPixels(run, rgb, ws, lo, hi);

  const int ring = level.ring_rows, stride = wb + level.pad, pad = level.pad;
  const int hoge_bins = hoge.num_bins(), hqc_planes = level.num_hqc_planes;
  GrowTo(ws.rings[0], static_cast<size_t>(hoge_bins) * ring * stride);
  GrowTo(ws.rings[1], static_cast<size_t>(hqc_planes + 1) * ring * stride);
  GrowTo(ws.histograms, static_cast<size_t>(wb) * hoge_bins);
  ws.counts.assign(hqc_planes + 1, 0);
  GrowTo(ws.touched, static_cast<size_t>(block) * block);
  std::vector<float> sqrt_of_count(block * block + 1);  // sqrt(h_I) of n pixels' colour.
  for (int n = 0; n <= block * block; ++n) {
    sqrt_of_count[n] = std::sqrt(static_cast<float>(n) / (block * block));
  }
  GrowTo(ws.correlation, 2 * wb);  // room to repeat a rotation's first columns.
  size_t most_entries = 0;
  for (const TemplateLevel& tl : level.templates) {
    for (const auto& entries : tl.entries) {
      most_entries = std::max({most_entries, entries[0].size(), entries[1].size()});
    }
  }
  GrowTo(ws.rows, most_entries);
  GrowTo(ws.weights, most_entries);
  GrowTo(ws.slot_of, ring);

  hoge.Start(ws.grey.data(), w, h, /*wrap_columns=*/true, lo, hi);
  auto repeat_seam = [&](float* row) {
    for (int i = 0; i < pad; ++i) row[wb + i] = row[i];  // pad < wb: the template fits.
  };
  for (int by = 0; by < hb; ++by) {
    const int slot = by % ring;
    hoge.BlockRow(by, ws.histograms.data());
    for (int bin = 0; bin < hoge_bins; ++bin) {
      float* row = &ws.rings[0][(static_cast<size_t>(bin) * ring + slot) * stride];
      const float* hist = &ws.histograms[static_cast<size_t>(bin) * wb];
      std::copy(hist, hist + wb, row);
      SqrtInPlace(row, wb);  // histograms are >= 0.
      repeat_seam(row);
    }
    if (hqc_planes > 0) {
      // A block has at most block^2 of the colours, mostly one or two: zero the rows, then
      // write each block's few non-zero sqrt(h_I) (eq. 3) only. The last plane (colours no
      // template has) takes writes but is never read.
      float* rows = &ws.rings[1][static_cast<size_t>(slot) * stride];
      const size_t plane_stride = static_cast<size_t>(ring) * stride;
      for (int plane = 0; plane < hqc_planes; ++plane) {
        std::fill_n(rows + plane * plane_stride, wb, 0.0f);
      }
      const std::uint16_t* colour = &ws.colour[static_cast<size_t>(by) * block * w];
      if (block == 4) {
        HqcBlockRow4(colour, w, wb, level.plane_of_colour.data(), sqrt_of_count.data(), rows,
                     plane_stride);
      } else {
        HqcBlockRowAnySize(colour, w, wb, block, level.plane_of_colour.data(), sqrt_of_count.data(),
                           ws.counts.data(), ws.touched.data(), rows, plane_stride);
      }
      for (int plane = 0; plane < hqc_planes; ++plane) repeat_seam(rows + plane * plane_stride);
    }
    if (by >= ring - 1) CorrelateRow(run, by - ring + 1, ws);
  }
  for (int y = std::max(0, hb - ring + 1); y < hb; ++y) CorrelateRow(run, y, ws);
}

}  // namespace

SoftDetection SoftDetector::Detect(const ImageRgb8& rgb, Workspace& workspace) const {
  return Detect(rgb, workspace, 1);
}

SoftDetection SoftDetector::Detect(const ImageRgb8& rgb, Workspace& workspace,
                                   int max_threads) const {
  const Impl& im = *impl_;
  if (rgb.empty() || rgb.width < 1 || rgb.height < 1) {
    throw InputError(
        Problem{.key = "panorama rgb", .value = "empty image", .expected = "expected pixels"});
  }
  if (rgb.channels != 3) {
    throw InputError(Problem{.key = "panorama rgb",
                             .value = std::to_string(rgb.channels) + " channel(s)",
                             .expected = "expected an 8-bit image with 3 channels (R, G, B)"});
  }
  if (rgb.width != im.camera.width || rgb.height != im.camera.height) {
    throw InputError(
        Problem{.key = "panorama rgb",
                .value = std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + " px",
                .expected = "expected the detector's " + std::to_string(im.camera.width) + "x" +
                            std::to_string(im.camera.height) + " px"});
  }
  if (!workspace.buffers_) workspace.buffers_ = std::make_unique<Workspace::Buffers>();
  Workspace::Buffers& ws = *workspace.buffers_;
  const int num_templates = static_cast<int>(im.templates.size());
  const int num_variants = im.options.match_mirrored ? 2 : 1;
  const int bw = im.base.width_blocks, bh = im.base.height_blocks;
  const size_t base_size = static_cast<size_t>(bw) * bh;

  // Levels in groups of about equal pixel counts (largest first, each to the lightest group):
  // one group per thread, each with its own buffers and maxima, merged by max (exact, so the
  // result has the same bits for any number of threads).
  std::vector<std::vector<int>> groups(std::max(1, max_threads));
  {
    std::vector<int> order;
    for (int l = 0; l < static_cast<int>(im.levels.size()); ++l) {
      if (im.levels[l].any_fits) order.push_back(l);
    }
    const auto pixels = [&](int l) {
      return static_cast<double>(im.levels[l].size.width_px) * im.levels[l].size.height_px;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return pixels(a) > pixels(b); });
    std::vector<double> load(groups.size(), 0.0);
    for (int l : order) {
      const size_t g = std::min_element(load.begin(), load.end()) - load.begin();
      groups[g].push_back(l);
      load[g] += pixels(l);
    }
    while (groups.size() > 1 && groups.back().empty()) groups.pop_back();
  }
  if (ws.others.size() + 1 < groups.size()) ws.others.resize(groups.size() - 1);
  const auto run_group = [&](int g) {
    DetectBuffers& buffers = g == 0 ? ws : ws.others[g - 1];
    buffers.maxima.assign(base_size * num_templates * num_variants * 2, 0.0f);
    internal::HogeRowFilter hoge(im.options.hoge());
    for (int l : groups[g]) {
      const LevelRun run{.level = im.levels[l],
                         .templates = im.templates,
                         .quantiser = im.quantiser,
                         .num_variants = num_variants,
                         .block = im.options.block_px,
                         .base_width = bw,
                         .base_size = base_size};
      DetectLevel(run, rgb, hoge, buffers);
    }
  };
  const int num_groups = static_cast<int>(groups.size());
  if (num_groups == 1) {
    run_group(0);
  } else {
    cv::parallel_for_(
        cv::Range(0, num_groups),
        [&](const cv::Range& range) {
          for (int g = range.start; g < range.end; ++g) run_group(g);
        },
        num_groups);
    for (int g = 1; g < num_groups; ++g) {
      const std::vector<float>& other = ws.others[g - 1].maxima;
      for (size_t i = 0; i < ws.maxima.size(); ++i) ws.maxima[i] = std::max(ws.maxima[i], other[i]);
    }
  }

  SoftDetection detection;
  detection.block_px = im.options.block_px;
  for (int t = 0; t < num_templates; ++t) {
    ClassHeatmaps maps;
    maps.class_name = im.templates[t].class_name;
    maps.class_id = im.templates[t].class_id;
    maps.heatmap = ImageF32(bw, bh, 1);
    maps.hoge = ImageF32(bw, bh, 1);
    maps.hqc = ImageF32(bw, bh, 1);
    for (int v = 0; v < num_variants; ++v) {
      const float* hoge_max = &ws.maxima[((t * num_variants + v) * 2 + 0) * base_size];
      const float* hqc_max = &ws.maxima[((t * num_variants + v) * 2 + 1) * base_size];
      for (size_t i = 0; i < base_size; ++i) {
        const float a = hoge_max[i], b = hqc_max[i];
        maps.heatmap.data[i] = std::max(maps.heatmap.data[i], a * b);  // eq. 4, then V-A's max.
        maps.hoge.data[i] = std::max(maps.hoge.data[i], a);
        maps.hqc.data[i] = std::max(maps.hqc.data[i], b);
      }
    }
    std::vector<float> columns(bw, 0.0f);
    for (int y = 0; y < bh; ++y) {
      if (!im.row_in_band[t][y]) continue;
      const float* row = &maps.heatmap.data[static_cast<size_t>(y) * bw];
      for (int x = 0; x < bw; ++x) columns[x] = std::max(columns[x], row[x]);
    }
    maps.bearing = ColumnsToBearingHeatmap(columns, im.camera, maps.class_id, im.options.num_bins);
    detection.classes.push_back(std::move(maps));
  }
  return detection;
}

BearingHeatmap ColumnsToBearingHeatmap(const std::vector<float>& column_values,
                                       const PanoramaCamera& camera, int class_id, int num_bins) {
  BearingHeatmap heatmap(class_id, num_bins);
  const int n = static_cast<int>(column_values.size());
  const double column_px = static_cast<double>(camera.width) / n;
  if (num_bins <= n) {
    // Every bin is at least as wide as a column, so it holds at least one column centre.
    for (int x = 0; x < n; ++x) {
      const int bin = heatmap.BinOfBearing(camera.BearingOfX((x + 0.5) * column_px));
      heatmap.values[bin] = std::max(heatmap.values[bin], static_cast<double>(column_values[x]));
    }
  } else {
    for (int bin = 0; bin < num_bins; ++bin) {
      const double x = camera.XOfBearing(heatmap.BearingOfBin(bin)) / column_px - 0.5;
      const double x0 = std::floor(x);
      const double f = x - x0;
      const int i0 = ((static_cast<int>(x0) % n) + n) % n;
      const int i1 = (i0 + 1) % n;
      heatmap.values[bin] = (1.0 - f) * column_values[i0] + f * column_values[i1];
    }
  }
  return heatmap;
}

ImageRgb8 MirrorImage(const ImageRgb8& image) {
  ImageRgb8 out(image.width, image.height, image.channels);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      for (int c = 0; c < image.channels; ++c) {
        out.at(u, v, c) = image.at(image.width - 1 - u, v, c);
      }
    }
  }
  return out;
}

}  // namespace semloc::detection
