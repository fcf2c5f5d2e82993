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
// `run_index` into `dir`. They are written into `<dir>.partial-<pid>` first; a missing or empty
// `dir` is then replaced by it in one rename, and in a `dir` holding other files each of these
// is replaced in one step with metrics.json removed first and moved in last, so a `dir` with a
// metrics.json holds one run's files whole. Throws InputError if `dir` is a file or cannot be
// created, std::runtime_error if a file cannot be written (nothing of this run is left) or
// another writer created `dir` meanwhile.
void WriteClosedLoopOutputs(const ClosedLoopResult& result, int run_index,
                            const std::filesystem::path& dir);

}  // namespace semloc::harness
