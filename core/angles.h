#pragma once

#include <cmath>
#include <numbers>

namespace semloc {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr double DegToRad(double deg) { return deg * (kPi / 180.0); }
constexpr double RadToDeg(double rad) { return rad * (180.0 / kPi); }

// Wraps an angle (radians) to [-pi, pi). Finite input only.
inline double WrapAngle(double angle) {
  double wrapped = std::fmod(angle + kPi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  wrapped -= kPi;
  // fmod can return exactly 2*pi - eps rounding up to pi after the shift.
  return wrapped >= kPi ? wrapped - kTwoPi : wrapped;
}

// Signed smallest difference a - b, wrapped to [-pi, pi).
inline double AngleDifference(double a, double b) { return WrapAngle(a - b); }

}  // namespace semloc
