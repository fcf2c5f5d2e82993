#pragma once

// Direct 2D correlation of a float image with a small kernel, for the NCC numerators of the
// patch features (multimodal/patch_features.cpp).
namespace semloc::multimodal::internal {

// out[y * out_stride + x] = sum over i < kernel_h, j < kernel_w of
//   kernel[i * kernel_w + j] * source[(y + i) * source_stride + x + j]
// for x < out_w, y < out_h, summed in that order (i, then j) in float. The source must hold
// rows 0 .. out_h + kernel_h - 2 and columns 0 .. out_w + kernel_w - 2. Compiled per instruction
// set with the baseline's roundings (core/simd_clones.h): the same bits on every CPU.
void Correlate(const float* source, int source_stride, const float* kernel, int kernel_w,
               int kernel_h, int out_w, int out_h, float* out, int out_stride);

}  // namespace semloc::multimodal::internal
