#pragma once

#include <chrono>

namespace semloc::harness::internal {

using Clock = std::chrono::steady_clock;

// Wall time since `start`, milliseconds (what the jobs report as *_ms).
inline double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace semloc::harness::internal
