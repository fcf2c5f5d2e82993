#pragma once

#include <cstdint>

namespace semloc::sim::internal {

// Fills out[0 .. count) with standard normal draws addressed by (key, index): the same key always
// gives the same values, so the rows of an image can be filled in any order and on any thread.
// Each pair of values comes from SplitMix64 (core/random.h) of key + pair, whose two 32-bit halves
// are uniforms mapped through the normal quantile function, tabulated at 2^16 + 1 points and
// interpolated linearly (exact values in the outer 2^-16 of either tail). Hand-written because
// neither OpenCV nor the standard library has a counter-based generator (cv::RNG and
// std::mt19937_64 are sequential), and because this is faster than cv::RNG's normals, which were
// the largest part of the degradations (the noise stage took 19.3 ms with them and 4.4 ms with
// these, vectorised, per 2048 x 512 frame on one thread). Tested: moments, the Kolmogorov-Smirnov
// distance of two million draws, the tails past 4.5.
void FillCounterNormals(std::uint64_t key, int count, float* out);

// The standard normal quantile Phi^-1(p) for p in (0, 1), to about 1e-12 (bisection on erfc);
// for the table and tests.
double NormalQuantile(double p);

}  // namespace semloc::sim::internal
