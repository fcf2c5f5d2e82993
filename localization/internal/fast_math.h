#pragma once

#include <cmath>

#include "core/angles.h"

namespace semloc::localization::internal {

// atan2 with a maximum error of about 1e-5 rad (5.7e-4 deg), several times cheaper than
// std::atan2 and branch-light so loops over particles vectorise. Returns a value in [-pi, pi].
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = ax > ay ? ax : ay;
  const double lo = ax > ay ? ay : ax;
  const double t = lo / (hi > 0.0 ? hi : 1.0);
  const double t2 = t * t;
  // Minimax polynomial for atan on [0, 1].
  double r =
      t * (0.99997726 +
           t2 * (-0.33262347 +
                 t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.01172120)))));
  // Selects between constants only (exactly c - r and -r): GCC will not if-convert a
  // conditional subtraction under trapping math, and loops would not vectorise.
  r = r * (ay > ax ? -1.0 : 1.0) + (ay > ax ? 0.5 * kPi : 0.0);
  r = r * (x < 0.0 ? -1.0 : 1.0) + (x < 0.0 ? kPi : 0.0);
  return r * (y < 0.0 ? -1.0 : 1.0);
}

// FastAtan2 in float, written so a loop over arrays vectorises (no branches; the same
// polynomial, so its error is float rounding, ~1e-6 rad, on top of FastAtan2's).
inline float FastAtan2f(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = ax > ay ? ax : ay;
  const float lo = ax > ay ? ay : ax;
  const float t = lo / (hi > 0.0f ? hi : 1.0f);
  const float t2 = t * t;
  float r =
      t *
      (0.99997726f +
       t2 * (-0.33262347f +
             t2 * (0.19354346f + t2 * (-0.11643287f + t2 * (0.05265332f + t2 * -0.01172120f)))));
  // Selects between constants only: GCC (trapping math) will not if-convert a conditional
  // subtraction, and the loop would not vectorise.
  r = r * (ay > ax ? -1.0f : 1.0f) + (ay > ax ? 1.57079632679f : 0.0f);
  r = r * (x < 0.0f ? -1.0f : 1.0f) + (x < 0.0f ? 3.14159265359f : 0.0f);
  return r * (y < 0.0f ? -1.0f : 1.0f);
}

// Wraps an angle known to lie in [-3 pi, 3 pi) to [-pi, pi) without fmod.
inline double WrapNear(double a) {
  if (a >= kPi) a -= kTwoPi;
  if (a < -kPi) a += kTwoPi;
  return a;
}

}  // namespace semloc::localization::internal
