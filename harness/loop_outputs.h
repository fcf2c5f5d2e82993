#pragma once

#include <filesystem>
#include <string>

#include "harness/closed_loop.h"

namespace semloc::harness {

// metrics.json of run `run_index` (docs/formats.md fields, plus first_frame, succeeded, and
// kidnap_step and reconverged_step when kidnapped).
std::string MetricsJson(const ClosedLoopResult& result, int run_index);
// errors.csv: step,position_error_m,heading_error_deg,num_modes, then frame, the estimate and
// the truth (x_m, y_m, yaw_deg).
std::string ErrorsCsv(const DetectorRun& run);

// Writes metrics.json, errors.csv, trajectory_gt.txt, trajectory_est.txt (TUM, camera
// centre), report/ (harness/report.h) and report.html (harness/html_report.h) of run
// `run_index` into `dir` (created). Throws InputError if `dir` cannot be created,
// std::runtime_error if a file cannot be written.
void WriteClosedLoopOutputs(const ClosedLoopResult& result, int run_index,
                            const std::filesystem::path& dir);

}  // namespace semloc::harness
