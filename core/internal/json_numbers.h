#pragma once

// For core/*.cpp only: how the annotation files round their numbers.

#include <cmath>

namespace semloc::internal {

// User-facing JSON numbers keep 6 decimals (micro-degrees, micrometres): exact enough for ground
// truth, and free of float noise like 29.999999999999996 so files read well and re-serialise
// identically.
inline double Round6(double value) { return std::round(value * 1e6) / 1e6; }

}  // namespace semloc::internal
