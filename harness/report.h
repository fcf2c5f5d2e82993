#pragma once

#include <filesystem>

#include "harness/closed_loop.h"

namespace semloc::harness {

// Writes the pictures of run `run_index` of a closed-loop result into `dir` (created), PNG:
//   map_steps.png  the floor plan (occupied cells grey), landmarks by class, the true path so
//                  far, the particles (PF) and the true and estimated poses at each snapshot
//                  step (seed 000 Fig. 6-7);
//   errors.png     position and heading error over the steps, with the convergence limits;
//   heatmaps.png   observed vs expected (eq. 7 at the true pose) heatmaps per class at the
//                  run's heatmap step.
// Throws std::runtime_error if a file cannot be written.
void WriteReport(const ClosedLoopResult& result, int run_index, const std::filesystem::path& dir);

}  // namespace semloc::harness
