#pragma once

#include <cmath>

#include "core/angles.h"

namespace semloc::localization::internal {

// atan2 with a maximum error of about 1e-5 rad (5.7e-4 deg), several times cheaper than
// std::atan2 and branch-free so loops over particles vectorise. Returns a value in [-pi, pi].
// In float (FastAtan2f) the same polynomial adds float rounding, ~1e-6 rad.
template <typename T>
inline T FastAtan2Of(T y, T x) {
  const T ax = std::abs(x), ay = std::abs(y);
  const T hi = ax > ay ? ax : ay;
  const T lo = ax > ay ? ay : ax;
  const T t = lo / (hi > T(0) ? hi : T(1));
  const T t2 = t * t;
  // Minimax polynomial for atan on [0, 1].
  T r = t * (T(0.99997726) +
             t2 * (T(-0.33262347) +
                   t2 * (T(0.19354346) +
                         t2 * (T(-0.11643287) + t2 * (T(0.05265332) + t2 * T(-0.01172120))))));
  // Selects between constants only (exactly c - r and -r): GCC will not if-convert a
  // conditional subtraction under trapping math, and loops would not vectorise.
  r = r * (ay > ax ? T(-1) : T(1)) + (ay > ax ? T(0.5 * kPi) : T(0));
  r = r * (x < T(0) ? T(-1) : T(1)) + (x < T(0) ? T(kPi) : T(0));
  return r * (y < T(0) ? T(-1) : T(1));
}

inline double FastAtan2(double y, double x) { return FastAtan2Of(y, x); }
inline float FastAtan2f(float y, float x) { return FastAtan2Of(y, x); }

// Wraps an angle known to lie in [-3 pi, 3 pi) to [-pi, pi) without fmod.
inline double WrapNear(double a) {
  if (a >= kPi) a -= kTwoPi;
  if (a < -kPi) a += kTwoPi;
  return a;
}

}  // namespace semloc::localization::internal
