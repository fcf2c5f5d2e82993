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
  const double t = hi > 0.0 ? lo / hi : 0.0;
  const double t2 = t * t;
  // Minimax polynomial for atan on [0, 1].
  double r =
      t * (0.99997726 +
           t2 * (-0.33262347 +
                 t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.01172120)))));
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0.0) r = kPi - r;
  return y < 0.0 ? -r : r;
}

// Wraps an angle known to lie in [-3 pi, 3 pi) to [-pi, pi) without fmod.
inline double WrapNear(double a) {
  if (a >= kPi) a -= kTwoPi;
  if (a < -kPi) a += kTwoPi;
  return a;
}

}  // namespace semloc::localization::internal
