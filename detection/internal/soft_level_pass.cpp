#include "detection/internal/soft_level_pass.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "detection/internal/geometry.h"

namespace semloc::detection::internal {
namespace {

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
  if (!level.is_input_size && !level.shrinks) grown = ResizeArea(rgb, w, h);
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

}  // namespace

void DetectLevel(const LevelRun& run, const ImageRgb8& rgb, HogeRowFilter& hoge,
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

}  // namespace semloc::detection::internal
