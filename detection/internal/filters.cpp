#include "detection/internal/filters.h"

#include <bit>
#include <cstring>
#include <numbers>
#include <opencv2/core.hpp>

namespace semloc::detection::internal {

G2Taps MakeG2Taps(double sigma_px) {
  G2Taps taps;
  taps.radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  const int n = 2 * taps.radius + 1;
  std::vector<double> g(n), p(n), o(n);
  double g_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i - taps.radius) / sigma_px;
    g[i] = std::exp(-0.5 * x * x);
    g_sum += g[i];
  }
  double p_mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i - taps.radius) / sigma_px;
    g[i] /= g_sum;
    p[i] = (x * x - 1.0) * g[i];
    o[i] = x * g[i];
    p_mean += p[i] / n;
  }
  taps.p.resize(n);
  taps.q.resize(n);
  taps.o.resize(n);
  for (int i = 0; i < n; ++i) {
    // Removing the mean keeps the second derivative's zero DC response after sampling.
    taps.p[i] = static_cast<float>(p[i] - p_mean);
    taps.q[i] = static_cast<float>(g[i]);
    taps.o[i] = static_cast<float>(o[i]);
  }
  return taps;
}

std::vector<SteeringWeights> SteeringOf(int num_orientations) {
  std::vector<SteeringWeights> weights(num_orientations);
  for (int t = 0; t < num_orientations; ++t) {
    const double angle = t * std::numbers::pi / num_orientations;
    const double c = std::cos(angle), s = std::sin(angle);
    weights[t] = {c * c, 2.0 * c * s, s * s};
  }
  return weights;
}

double HogeEpsilon(const G2Taps& taps, const HogeOptions& options, double grey_range) {
  // Response of p(x) q(y) (sum q = 1) at offset x0 from a unit vertical step: the sum of the taps
  // that land on the bright side.
  double largest = 0.0;
  const int n = static_cast<int>(taps.p.size());
  for (int start = 0; start < n; ++start) {
    double response = 0.0;
    for (int i = start; i < n; ++i) response += taps.p[i];
    largest = std::max(largest, std::abs(response));
  }
  const double peak = largest * grey_range;
  return options.epsilon_fraction * options.block_px * options.block_px * peak * peak;
}

ColourQuantiser::ColourQuantiser(int k) : k_(k) {
  // Non-negative floats are ordered as their bit patterns: bisect on those.
  const std::uint32_t top = std::bit_cast<std::uint32_t>(255.0f);
  for (int level = 1; level < k; ++level) {
    std::uint32_t lo = 0, hi = top;  // QuantiseLevel(lo) < level <= QuantiseLevel(hi).
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (QuantiseLevel(std::bit_cast<float>(mid), k) >= level ? hi : lo) = mid;
    }
    thresholds_.push_back(std::bit_cast<float>(hi));
  }
  for (int v = 0; v < 256; ++v)
    level8_[v] = static_cast<std::uint8_t>(Level(static_cast<float>(v)));
}

namespace {

// vq, vp, vo = sum over taps j of q[j], p[j], o[j] times rows[j] (n values each).
SEMLOC_SIMD_CLONES
void VerticalFactors(const float* const* rows, const float* q, const float* p, const float* o,
                     int taps, int n, float* __restrict vq, float* __restrict vp,
                     float* __restrict vo) {
  std::memset(vq, 0, sizeof(float) * n);
  std::memset(vp, 0, sizeof(float) * n);
  std::memset(vo, 0, sizeof(float) * n);
  for (int j = 0; j < taps; ++j) {
    const float* __restrict row = rows[j];
    const float wq = q[j], wp = p[j], wo = o[j];
    for (int u = 0; u < n; ++u) {
      const float x = row[u];
      vq[u] += wq * x;
      vp[u] += wp * x;
      vo[u] += wo * x;
    }
  }
}

// The basis responses a = p * vq, b = o * vo, c = q * vp along the (padded) row, and their six
// products added into `products` ([k * n + u]: aa, bb, cc, ab, ac, bc).
SEMLOC_SIMD_CLONES
void HorizontalProducts(const float* vq, const float* vp, const float* vo, const float* p,
                        const float* q, const float* o, int taps, int n, float* __restrict a,
                        float* __restrict b, float* __restrict c, float* __restrict products) {
  std::memset(a, 0, sizeof(float) * n);
  std::memset(b, 0, sizeof(float) * n);
  std::memset(c, 0, sizeof(float) * n);
  for (int i = 0; i < taps; ++i) {
    const float* __restrict sq = vq + i;
    const float* __restrict so = vo + i;
    const float* __restrict sp = vp + i;
    const float wp = p[i], wo = o[i], wq = q[i];
    for (int u = 0; u < n; ++u) {
      a[u] += wp * sq[u];
      b[u] += wo * so[u];
      c[u] += wq * sp[u];
    }
  }
  float* __restrict saa = products;
  float* __restrict sbb = products + n;
  float* __restrict scc = products + 2 * n;
  float* __restrict sab = products + 3 * n;
  float* __restrict sac = products + 4 * n;
  float* __restrict sbc = products + 5 * n;
  for (int u = 0; u < n; ++u) {
    saa[u] += a[u] * a[u];
    sbb[u] += b[u] * b[u];
    scc[u] += c[u] * c[u];
    sab[u] += a[u] * b[u];
    sac[u] += a[u] * c[u];
    sbc[u] += b[u] * c[u];
  }
}

// The same two kernels for a radius known at compile time: the taps unroll and the three sums
// stay in registers, one pass over the row instead of one per tap.
template <int R>
[[gnu::always_inline]] inline void VerticalFactorsFixed(const float* const* rows, const float* q,
                                                        const float* p, const float* o, int n,
                                                        float* __restrict vq, float* __restrict vp,
                                                        float* __restrict vo) {
  constexpr int kTaps = 2 * R + 1;
  const float* row[kTaps];
  float wq[kTaps], wp[kTaps], wo[kTaps];
  for (int j = 0; j < kTaps; ++j) row[j] = rows[j], wq[j] = q[j], wp[j] = p[j], wo[j] = o[j];
#pragma GCC ivdep
  for (int u = 0; u < n; ++u) {
    float sq = 0.0f, sp = 0.0f, so = 0.0f;
    for (int j = 0; j < kTaps; ++j) {
      const float x = row[j][u];
      sq += wq[j] * x;
      sp += wp[j] * x;
      so += wo[j] * x;
    }
    vq[u] = sq, vp[u] = sp, vo[u] = so;
  }
}

// kFirst: the block row's first pixel row, whose products start the sums (no zeroing pass).
template <int R, bool kFirst>
[[gnu::always_inline]] inline void HorizontalProductsFixed(const float* vq, const float* vp,
                                                           const float* vo, const float* p,
                                                           const float* q, const float* o, int n,
                                                           float* __restrict products) {
  constexpr int kTaps = 2 * R + 1;
  float wp[kTaps], wq[kTaps], wo[kTaps];
  for (int i = 0; i < kTaps; ++i) wp[i] = p[i], wq[i] = q[i], wo[i] = o[i];
  float* __restrict saa = products;
  float* __restrict sbb = products + n;
  float* __restrict scc = products + 2 * n;
  float* __restrict sab = products + 3 * n;
  float* __restrict sac = products + 4 * n;
  float* __restrict sbc = products + 5 * n;
#pragma GCC ivdep
  for (int u = 0; u < n; ++u) {
    float a = 0.0f, b = 0.0f, c = 0.0f;
    for (int i = 0; i < kTaps; ++i) {
      a += wp[i] * vq[u + i];
      b += wo[i] * vo[u + i];
      c += wq[i] * vp[u + i];
    }
    if (kFirst) {
      saa[u] = a * a, sbb[u] = b * b, scc[u] = c * c;
      sab[u] = a * b, sac[u] = a * c, sbc[u] = b * c;
    } else {
      saa[u] += a * a, sbb[u] += b * b, scc[u] += c * c;
      sab[u] += a * b, sac[u] += a * c, sbc[u] += b * c;
    }
  }
}

#define SEMLOC_G2_FIXED(R)                                                                         \
  SEMLOC_SIMD_CLONES void VerticalFactors##R(const float* const* rows, const float* q,             \
                                             const float* p, const float* o, int n, float* vq,     \
                                             float* vp, float* vo) {                               \
    VerticalFactorsFixed<R>(rows, q, p, o, n, vq, vp, vo);                                         \
  }                                                                                                \
  SEMLOC_SIMD_CLONES void HorizontalProducts##R(const float* vq, const float* vp, const float* vo, \
                                                const float* p, const float* q, const float* o,    \
                                                int n, float* products, bool first) {              \
    if (first) return HorizontalProductsFixed<R, true>(vq, vp, vo, p, q, o, n, products);          \
    HorizontalProductsFixed<R, false>(vq, vp, vo, p, q, o, n, products);                           \
  }
SEMLOC_G2_FIXED(2)
SEMLOC_G2_FIXED(3)
SEMLOC_G2_FIXED(4)
SEMLOC_G2_FIXED(5)
SEMLOC_G2_FIXED(6)
#undef SEMLOC_G2_FIXED

using VerticalKernel = void (*)(const float* const*, const float*, const float*, const float*, int,
                                float*, float*, float*);
using HorizontalKernel = void (*)(const float*, const float*, const float*, const float*,
                                  const float*, const float*, int, float*, bool);
// Kernels for radii 2 .. 6 (sigma 0.5 .. 2 px), nullptr otherwise.
VerticalKernel VerticalKernelFor(int radius) {
  switch (radius) {
    case 2:
      return VerticalFactors2;
    case 3:
      return VerticalFactors3;
    case 4:
      return VerticalFactors4;
    case 5:
      return VerticalFactors5;
    case 6:
      return VerticalFactors6;
    default:
      return nullptr;
  }
}
HorizontalKernel HorizontalKernelFor(int radius) {
  switch (radius) {
    case 2:
      return HorizontalProducts2;
    case 3:
      return HorizontalProducts3;
    case 4:
      return HorizontalProducts4;
    case 5:
      return HorizontalProducts5;
    case 6:
      return HorizontalProducts6;
    default:
      return nullptr;
  }
}

// Energies of eq. 1 and histograms of eq. 2 for n blocks from their six product sums
// (sums[k * n + bx]), written planar: histograms[bin * n + bx].
SEMLOC_SIMD_CLONES
void BlockHistogramsOf(const double* sums, int n, const SteeringWeights* steer, int orientations,
                       double epsilon, double* __restrict energy, double* __restrict total,
                       float* __restrict histograms) {
  for (int bx = 0; bx < n; ++bx) total[bx] = 0.0;
  for (int t = 0; t < orientations; ++t) {
    // r_t = al a + be b + ga c, so sum r_t^2 is a quadratic form in the six product sums.
    const double aa = steer[t].a * steer[t].a, bb = steer[t].b * steer[t].b;
    const double cc = steer[t].c * steer[t].c, ab = 2.0 * steer[t].a * steer[t].b;
    const double ac = 2.0 * steer[t].a * steer[t].c, bc = 2.0 * steer[t].b * steer[t].c;
    double* e = energy + static_cast<size_t>(t) * n;
    for (int bx = 0; bx < n; ++bx) {
      const double value = aa * sums[bx] + bb * sums[n + bx] + cc * sums[2 * n + bx] +
                           ab * sums[3 * n + bx] + ac * sums[4 * n + bx] + bc * sums[5 * n + bx];
      e[bx] = value > 0.0 ? value : 0.0;
      total[bx] += e[bx];
    }
  }
  // total becomes 1 / (epsilon + total), eq. 2's normalisation.
  for (int bx = 0; bx < n; ++bx) total[bx] = 1.0 / (epsilon + total[bx]);
  for (int t = 0; t < orientations; ++t) {
    const double* e = energy + static_cast<size_t>(t) * n;
    float* h = histograms + static_cast<size_t>(t) * n;
    for (int bx = 0; bx < n; ++bx) h[bx] = static_cast<float>(e[bx] * total[bx]);
  }
  float* h = histograms + static_cast<size_t>(orientations) * n;
  for (int bx = 0; bx < n; ++bx) h[bx] = static_cast<float>(epsilon * total[bx]);
}

}  // namespace

HogeRowFilter::HogeRowFilter(const HogeOptions& options)
    : options_(options),
      taps_(MakeG2Taps(options.sigma_px)),
      steer_(SteeringOf(options.num_orientations)) {}

void HogeRowFilter::Start(const float* grey, int width, int height, bool wrap_columns, float lo,
                          float hi) {
  grey_ = grey;
  width_ = width;
  height_ = height;
  epsilon_ = HogeEpsilon(taps_, options_, static_cast<double>(hi) - lo);
  const int r = taps_.radius;
  column_of_padded_.resize(width + 2 * r);
  for (int i = 0; i < width + 2 * r; ++i) {
    column_of_padded_[i] = cv::borderInterpolate(
        i - r, width, wrap_columns ? cv::BORDER_WRAP : cv::BORDER_REFLECT_101);
  }
  // Three padded factor rows, then a, b, c scratch rows, then the six product rows.
  vq_.resize(static_cast<size_t>(width + 2 * r) * 3 + static_cast<size_t>(width) * 3);
  products_.resize(static_cast<size_t>(width) * 6);
}

void HogeRowFilter::BlockRow(int by, float* histograms) {
  const int r = taps_.radius, taps = 2 * r + 1, n = width_, block = options_.block_px;
  const int padded = n + 2 * r;
  float* vq = vq_.data();
  float* vp = vq + padded;
  float* vo = vp + padded;
  float* a = vo + padded;
  float* b = a + n;
  float* c = b + n;
  const VerticalKernel vertical = VerticalKernelFor(r);
  const HorizontalKernel horizontal = HorizontalKernelFor(r);
  if (!horizontal) std::fill(products_.begin(), products_.end(), 0.0f);
  std::vector<const float*>& rows = rows_;
  rows.resize(taps);
  for (int v = by * block; v < (by + 1) * block; ++v) {
    for (int j = 0; j < taps; ++j) {
      rows[j] = grey_ + static_cast<size_t>(
                            cv::borderInterpolate(v + j - r, height_, cv::BORDER_REFLECT_101)) *
                            n;
    }
    if (vertical) {
      vertical(rows.data(), taps_.q.data(), taps_.p.data(), taps_.o.data(), n, vq + r, vp + r,
               vo + r);
    } else {
      VerticalFactors(rows.data(), taps_.q.data(), taps_.p.data(), taps_.o.data(), taps, n, vq + r,
                      vp + r, vo + r);
    }
    for (int i = 0; i < padded; ++i) {
      if (i >= r && i < n + r) continue;
      const int from = column_of_padded_[i] + r;
      vq[i] = vq[from], vp[i] = vp[from], vo[i] = vo[from];
    }
    if (horizontal) {
      horizontal(vq, vp, vo, taps_.p.data(), taps_.q.data(), taps_.o.data(), n, products_.data(),
                 v == by * block);
    } else {
      HorizontalProducts(vq, vp, vo, taps_.p.data(), taps_.q.data(), taps_.o.data(), taps, n, a, b,
                         c, products_.data());
    }
  }
  const int blocks = n / block;
  sums_.resize(static_cast<size_t>(blocks) * 6);
  energy_.resize(static_cast<size_t>(blocks) * (options_.num_orientations + 1));
  for (int k = 0; k < 6; ++k) {
    const float* row = &products_[static_cast<size_t>(k) * n];
    for (int bx = 0; bx < blocks; ++bx) {
      float sum = 0.0f;
      for (int u = bx * block; u < (bx + 1) * block; ++u) sum += row[u];
      sums_[static_cast<size_t>(k) * blocks + bx] = sum;
    }
  }
  if (epsilon_ > 0.0) {
    BlockHistogramsOf(
        sums_.data(), blocks, steer_.data(), options_.num_orientations, epsilon_, energy_.data(),
        energy_.data() + static_cast<size_t>(blocks) * options_.num_orientations, histograms);
  } else {
    // epsilon is 0 only for a constant image, whose energies are rounding noise: no structure.
    std::fill(histograms, histograms + static_cast<size_t>(blocks) * options_.num_orientations,
              0.0f);
    std::fill_n(histograms + static_cast<size_t>(blocks) * options_.num_orientations, blocks, 1.0f);
  }
}

}  // namespace semloc::detection::internal
