#pragma once

#include <filesystem>
#include <string>

#include "harness/closed_loop.h"

namespace semloc::harness {

// One self-contained page (no network, no files beside it) for run `run_index` of a closed-loop
// result: the verdict, the metrics.json fields as a table, the position and heading errors per
// step as an inline SVG plot with the convergence limits, the pictures of `pictures_dir`
// (map_steps.png, heatmaps.png, errors.png from WriteReport, embedded as data URIs; those
// missing are left out) and the per-step table of errors.csv. Throws std::runtime_error if a
// picture exists but cannot be read.
std::string RunReportHtml(const ClosedLoopResult& result, int run_index,
                          const std::filesystem::path& pictures_dir);

// The error plot alone: an <svg> element, position error (metres, left axis) and heading error
// (degrees, right axis) over the steps, one polyline point per step.
std::string ErrorPlotSvg(const DetectorRun& run);

// `text` with &, <, >, " and ' escaped for HTML text and attribute values.
std::string HtmlEscape(const std::string& text);

// RFC 4648 base64 of `bytes` (with padding), for data URIs.
std::string Base64(const std::string& bytes);

}  // namespace semloc::harness
