#include "detection/reference/reference_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "detection/internal/geometry.h"

namespace semloc::detection::reference {
namespace {

int Wrap(int u, int n) { return ((u % n) + n) % n; }

int Reflect101(int v, int n) {
  if (n == 1) return 0;
  while (v < 0 || v >= n) v = v < 0 ? -v : 2 * n - 2 - v;
  return v;
}

struct Taps {
  int radius = 0;
  std::vector<double> p, q, o;
};

// The G2 basis factors, as written in detection/internal/filters.h's contract.
Taps MakeTaps(double sigma) {
  Taps t;
  t.radius = static_cast<int>(std::ceil(3.0 * sigma));
  const int n = 2 * t.radius + 1;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i - t.radius) / sigma;
    t.q.push_back(std::exp(-0.5 * x * x));
    sum += t.q.back();
  }
  double mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i - t.radius) / sigma;
    t.q[i] /= sum;
    t.p.push_back((x * x - 1.0) * t.q[i]);
    t.o.push_back(x * t.q[i]);
    mean += t.p[i] / n;
  }
  for (double& v : t.p) v -= mean;
  return t;
}

}  // namespace

Histograms Hoge(const ImageF32& grey, const HogeOptions& options, bool wrap_columns) {
  const Taps taps = MakeTaps(options.sigma_px);
  const int r = taps.radius, n = 2 * r + 1, W = grey.width, H = grey.height;
  const int B = options.block_px, T = options.num_orientations;
  // The steered 2D kernels G_{2, theta_t} of eq. 1, theta_t = t pi / T.
  std::vector<std::vector<double>> kernels(T, std::vector<double>(n * n));
  for (int t = 0; t < T; ++t) {
    const double th = t * std::numbers::pi / T, c = std::cos(th), s = std::sin(th);
    for (int dy = 0; dy < n; ++dy) {
      for (int dx = 0; dx < n; ++dx) {
        kernels[t][dy * n + dx] = c * c * taps.p[dx] * taps.q[dy] +
                                  2 * c * s * taps.o[dx] * taps.o[dy] +
                                  s * s * taps.q[dx] * taps.p[dy];
      }
    }
  }
  double lo = grey.data[0], hi = grey.data[0];
  for (float v : grey.data) lo = std::min<double>(lo, v), hi = std::max<double>(hi, v);
  double largest = 0.0;  // |G2_0| on a unit step edge at every offset.
  for (int x0 = -r; x0 <= r; ++x0) {
    double response = 0.0;
    for (int dx = -r; dx <= r; ++dx) response += (x0 + dx >= 0) ? taps.p[dx + r] : 0.0;
    largest = std::max(largest, std::abs(response));
  }
  const double epsilon =
      options.epsilon_fraction * B * B * (largest * (hi - lo)) * (largest * (hi - lo));

  Histograms h;
  h.width_blocks = W / B;
  h.height_blocks = H / B;
  h.num_bins = T + 1;
  h.values.assign(static_cast<size_t>(h.width_blocks) * h.height_blocks * h.num_bins, 0.0);
  for (int by = 0; by < h.height_blocks; ++by) {
    for (int bx = 0; bx < h.width_blocks; ++bx) {
      std::vector<double> energy(T, 0.0);  // eq. 1 with Omega = this block.
      for (int v = by * B; v < (by + 1) * B; ++v) {
        for (int u = bx * B; u < (bx + 1) * B; ++u) {
          for (int t = 0; t < T; ++t) {
            double response = 0.0;
            for (int dy = -r; dy <= r; ++dy) {
              for (int dx = -r; dx <= r; ++dx) {
                const int uu = wrap_columns ? Wrap(u + dx, W) : Reflect101(u + dx, W);
                response += kernels[t][(dy + r) * n + dx + r] * grey.at(uu, Reflect101(v + dy, H));
              }
            }
            energy[t] += response * response;
          }
        }
      }
      double total = 0.0;
      for (double e : energy) total += e;
      double* out = &h.values[(static_cast<size_t>(by) * h.width_blocks + bx) * h.num_bins];
      if (epsilon > 0.0) {
        for (int t = 0; t < T; ++t) out[t] = energy[t] / (epsilon + total);  // eq. 2.
        out[T] = epsilon / (epsilon + total);
      } else {
        out[T] = 1.0;
      }
    }
  }
  return h;
}

Histograms Hqc(const ImageF32& rgb, const HqcOptions& options) {
  const int k = options.levels_per_channel, B = options.block_px;
  Histograms h;
  h.width_blocks = rgb.width / B;
  h.height_blocks = rgb.height / B;
  h.num_bins = k * k * k;
  h.values.assign(static_cast<size_t>(h.width_blocks) * h.height_blocks * h.num_bins, 0.0);
  for (int v = 0; v < h.height_blocks * B; ++v) {
    for (int u = 0; u < h.width_blocks * B; ++u) {
      int level[3];
      for (int c = 0; c < 3; ++c) {
        // Nearest of the k levels 0, 255/(k-1), ..., 255 (the same expression as the library).
        const long l = std::lround(static_cast<double>(rgb.at(u, v, c)) * (k - 1) / 255.0);
        level[c] = static_cast<int>(std::clamp<long>(l, 0, k - 1));
      }
      const int index = (level[0] * k + level[1]) * k + level[2];
      h.values[(static_cast<size_t>(v / B) * h.width_blocks + u / B) * h.num_bins + index] +=
          1.0 / (B * B);
    }
  }
  return h;
}

namespace {

ImageF32 ToFloat(const ImageRgb8& image) {
  ImageF32 out(image.width, image.height, image.channels);
  for (size_t i = 0; i < image.data.size(); ++i) out.data[i] = image.data[i];
  return out;
}

ImageF32 Grey(const ImageF32& rgb) {
  ImageF32 out(rgb.width, rgb.height, 1);
  for (int v = 0; v < rgb.height; ++v) {
    for (int u = 0; u < rgb.width; ++u) {
      out.at(u, v) = 0.299f * rgb.at(u, v, 0) + 0.587f * rgb.at(u, v, 1) + 0.114f * rgb.at(u, v, 2);
    }
  }
  return out;
}

ImageRgb8 Crop(const ImageRgb8& image, int B) {
  const int w = image.width / B * B, h = image.height / B * B;
  const int u0 = (image.width - w) / 2, v0 = (image.height - h) / 2;
  ImageRgb8 out(w, h, image.channels);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      for (int c = 0; c < image.channels; ++c) out.at(u, v, c) = image.at(u0 + u, v0 + v, c);
  return out;
}

// SoftTemplate::mask, read literally: a block takes part when at least min_coverage of its
// pixels are non-zero; the others' histograms are zeroed. Returns the number taking part.
int KeepMaskedBlocks(const ImageRgb8& mask, int B, double min_coverage, Histograms& h) {
  int used = 0;
  for (int by = 0; by < h.height_blocks; ++by) {
    for (int bx = 0; bx < h.width_blocks; ++bx) {
      int covered = 0;
      for (int v = by * B; v < (by + 1) * B; ++v)
        for (int u = bx * B; u < (bx + 1) * B; ++u) covered += mask.at(u, v) != 0 ? 1 : 0;
      if (covered >= min_coverage * B * B) {
        ++used;
        continue;
      }
      for (int bin = 0; bin < h.num_bins; ++bin) {
        h.values[(static_cast<size_t>(by) * h.width_blocks + bx) * h.num_bins + bin] = 0.0;
      }
    }
  }
  return used;
}

// Eq. 3 at one pyramid level, before the maximum over levels: Corr(sqrt F(I^s), sqrt F(T)) / b_T
// for every top-left placement (bx, by), columns wrapping across the seam. Blocks a mask leaves
// out have all-zero template histograms, so they add nothing; b_T = used_blocks counts the rest.
std::vector<double> Correlation(const Histograms& image, const Histograms& templ, int used_blocks) {
  const int rows = image.height_blocks - templ.height_blocks + 1;
  std::vector<double> out(static_cast<size_t>(std::max(rows, 0)) * image.width_blocks, 0.0);
  const double blocks = used_blocks;
  for (int by = 0; by < rows; ++by) {
    for (int bx = 0; bx < image.width_blocks; ++bx) {
      double sum = 0.0;
      for (int j = 0; j < templ.height_blocks; ++j) {
        for (int i = 0; i < templ.width_blocks; ++i) {
          for (int bin = 0; bin < image.num_bins; ++bin) {
            sum += std::sqrt(image.at(Wrap(bx + i, image.width_blocks), by + j, bin)) *
                   std::sqrt(templ.at(i, j, bin));
          }
        }
      }
      out[static_cast<size_t>(by) * image.width_blocks + bx] = sum / blocks;
    }
  }
  return out;
}

}  // namespace

std::vector<ClassResult> Detect(const ImageRgb8& rgb, const PanoramaCamera& camera,
                                const std::vector<SoftTemplate>& templates,
                                const SoftDetectorOptions& options) {
  const int B = options.block_px;
  const internal::LevelSize base = internal::PyramidLevelSize(camera.width, camera.height, 1.0, B);
  const ImageF32 full = ToFloat(rgb);
  std::vector<ClassResult> results;
  for (const SoftTemplate& t : templates) {
    std::vector<ImageRgb8> variants = {Crop(t.image, B)};
    std::vector<ImageRgb8> masks = {t.mask.empty() ? ImageRgb8() : Crop(t.mask, B)};
    if (options.match_mirrored) {
      variants.push_back(MirrorImage(variants[0]));
      masks.push_back(t.mask.empty() ? ImageRgb8() : MirrorImage(masks[0]));
    }
    ClassResult result;
    result.width_blocks = base.width_blocks;
    result.height_blocks = base.height_blocks;
    result.heatmap.assign(static_cast<size_t>(base.width_blocks) * base.height_blocks, 0.0);
    for (size_t v = 0; v < variants.size(); ++v) {
      const ImageF32 tf = ToFloat(variants[v]);
      Histograms th = Hoge(Grey(tf), options.hoge(), false);
      Histograms tq = Hqc(tf, options.hqc());
      int used = th.width_blocks * th.height_blocks;
      if (!masks[v].empty()) {
        used = KeepMaskedBlocks(masks[v], B, options.min_mask_coverage, th);
        KeepMaskedBlocks(masks[v], B, options.min_mask_coverage, tq);
      }
      std::vector<double> h_hoge(result.heatmap.size(), 0.0), h_hqc(result.heatmap.size(), 0.0);
      for (double scale : options.scales) {
        const internal::LevelSize size =
            internal::PyramidLevelSize(camera.width, camera.height, scale, B);
        if (th.width_blocks > size.width_blocks) continue;
        const ImageF32 level = internal::ResizeArea(full, size.width_px, size.height_px);
        const Histograms ih = Hoge(Grey(level), options.hoge(), true);
        const Histograms iq = Hqc(level, options.hqc());
        const std::vector<double> ch = Correlation(ih, th, used), cq = Correlation(iq, tq, used);
        const std::vector<int> columns =
            internal::PlacementColumns(base.width_blocks, size.width_blocks, th.width_blocks);
        const std::vector<int> rows = internal::PlacementRows(
            base.height_blocks, static_cast<double>(size.height_px) / base.height_px,
            size.height_blocks, th.height_blocks);
        for (int y = 0; y < base.height_blocks; ++y) {
          if (rows[y] < 0) continue;
          for (int x = 0; x < base.width_blocks; ++x) {
            const size_t at = static_cast<size_t>(rows[y]) * size.width_blocks + columns[x];
            const size_t out = static_cast<size_t>(y) * base.width_blocks + x;
            h_hoge[out] = std::max(h_hoge[out], ch[at]);  // eq. 3: max over scales.
            h_hqc[out] = std::max(h_hqc[out], cq[at]);
          }
        }
      }
      for (size_t i = 0; i < result.heatmap.size(); ++i) {
        result.heatmap[i] = std::max(result.heatmap[i], h_hoge[i] * h_hqc[i]);  // eq. 4, V-A.
      }
    }
    std::vector<float> columns(base.width_blocks, 0.0f);
    const double row_px = static_cast<double>(camera.height) / base.height_px * B;
    for (int y = 0; y < base.height_blocks; ++y) {
      const double elevation = camera.ElevationOfY((y + 0.5) * row_px);
      const double band_min = t.band ? t.band->min_elevation : options.band_min_elevation;
      const double band_max = t.band ? t.band->max_elevation : options.band_max_elevation;
      if (elevation < band_min || elevation > band_max) continue;
      for (int x = 0; x < base.width_blocks; ++x) {
        columns[x] = std::max<float>(
            columns[x], result.heatmap[static_cast<size_t>(y) * base.width_blocks + x]);
      }
    }
    result.bearing = ColumnsToBearingHeatmap(columns, camera, t.class_id, options.num_bins).values;
    results.push_back(std::move(result));
  }
  return results;
}

}  // namespace semloc::detection::reference
