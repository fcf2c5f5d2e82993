#pragma once

#include <cstdio>
#include <string>

namespace semloc::localization::internal {

// A number as it appears in error messages ("%g": 0.5, 1e-06, inf).
inline std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

}  // namespace semloc::localization::internal
