#include "multimodal/internal/correlation.h"

#include "core/simd_clones.h"

namespace semloc::multimodal::internal {
namespace {

// Eight floats in GCC's vector extension: AVX registers in the AVX2 and AVX-512 versions, pairs of
// SSE registers in the baseline one. Written out rather than left to the auto-vectoriser, which
// kept a block's sums on the stack. Unaligned is the same type, to be read and written anywhere a
// float may be (no function passes vectors by value: their ABI differs between the versions).
typedef float V8 __attribute__((vector_size(32)));
typedef float Unaligned __attribute__((vector_size(32), aligned(4), may_alias));

const Unaligned& At(const float* p) { return *reinterpret_cast<const Unaligned*>(p); }
Unaligned& At(float* p) { return *reinterpret_cast<Unaligned*>(p); }

// Sums of 64 consecutive outputs of one row, kept in eight registers while every tap is added:
// per tap one load and one multiply and add per vector, and eight independent sums hide the
// latency of the additions. Named variables, not an array: GCC then keeps the loop order.
inline void Block64(const float* source, long source_stride, const float* kernel, int kernel_w,
                    int kernel_h, float* out) {
  V8 s0 = {}, s1 = {}, s2 = {}, s3 = {}, s4 = {}, s5 = {}, s6 = {}, s7 = {};
  for (int i = 0; i < kernel_h; ++i) {
    const float* s = source + i * source_stride;
    const float* k = kernel + i * kernel_w;
    for (int j = 0; j < kernel_w; ++j) {
      const float tap = k[j];
      const float* p = s + j;
      s0 += tap * At(p);
      s1 += tap * At(p + 8);
      s2 += tap * At(p + 16);
      s3 += tap * At(p + 24);
      s4 += tap * At(p + 32);
      s5 += tap * At(p + 40);
      s6 += tap * At(p + 48);
      s7 += tap * At(p + 56);
    }
  }
  At(out) = s0;
  At(out + 8) = s1;
  At(out + 16) = s2;
  At(out + 24) = s3;
  At(out + 32) = s4;
  At(out + 40) = s5;
  At(out + 48) = s6;
  At(out + 56) = s7;
}

// The same for 8 outputs.
inline void Block8(const float* source, long source_stride, const float* kernel, int kernel_w,
                   int kernel_h, float* out) {
  V8 sum = {};
  for (int i = 0; i < kernel_h; ++i) {
    const float* s = source + i * source_stride;
    const float* k = kernel + i * kernel_w;
    for (int j = 0; j < kernel_w; ++j) sum += k[j] * At(s + j);
  }
  At(out) = sum;
}

}  // namespace

// Hand-written rather than cv::filter2D: for the 4-16 px patches filter2D reached a fraction of
// the machine's multiply-add rate, and above 129 taps it switches to a DFT, slower still for one
// image.
SEMLOC_SIMD_CLONES
void Correlate(const float* source, int source_stride, const float* kernel, int kernel_w,
               int kernel_h, int out_w, int out_h, float* out, int out_stride) {
  const long stride = source_stride;
  for (int y = 0; y < out_h; ++y) {
    const float* s = source + y * stride;
    float* row = out + static_cast<long>(y) * out_stride;
    // Blocks of 64, the last one moved back to end at the row's end: the outputs it repeats
    // come out the same (each is summed on its own, in one order), so rows of any width >= 64
    // take full blocks only. Narrower rows take blocks of 8 likewise.
    if (out_w >= 64) {
      for (int x = 0;; x += 64) {
        const int at = x + 64 <= out_w ? x : out_w - 64;
        Block64(s + at, stride, kernel, kernel_w, kernel_h, row + at);
        if (at + 64 >= out_w) break;
      }
      continue;
    }
    int x = 0;
    if (out_w >= 8) {
      for (;; x += 8) {
        const int at = x + 8 <= out_w ? x : out_w - 8;
        Block8(s + at, stride, kernel, kernel_w, kernel_h, row + at);
        if (at + 8 >= out_w) break;
      }
      continue;
    }
    // Rows narrower than 8, in the same order.
    for (; x < out_w; ++x) {
      float sum = 0.0f;
      for (int i = 0; i < kernel_h; ++i) {
        const float* si = s + i * stride + x;
        const float* k = kernel + i * kernel_w;
        for (int j = 0; j < kernel_w; ++j) sum += k[j] * si[j];
      }
      row[x] = sum;
    }
  }
}

}  // namespace semloc::multimodal::internal
