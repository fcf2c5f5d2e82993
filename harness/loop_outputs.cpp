#include "harness/loop_outputs.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "core/angles.h"
#include "core/dataset.h"
#include "core/error.h"
#include "core/text_file.h"
#include "harness/html_report.h"
#include "harness/internal/output_folder.h"
#include "harness/report.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

std::string JsonNumber(double value, int precision) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string MetricsJson(const ClosedLoopResult& result, int run_index) {
  const DetectorRun& run = result.runs.at(run_index);
  const localization::PoseError final_error = run.final_error();
  std::ostringstream out;
  out << "{\"scene\": " << JsonString(result.scene_name)
      << ", \"detector\": " << JsonString(run.detector)
      << ", \"localizer\": " << JsonString(ToString(result.localizer))
      << ", \"seed\": " << result.seed << ",\n \"steps\": " << run.steps.size()
      << ", \"particles\": " << result.num_particles
      << ",\n \"converged\": " << (run.converged_step ? "true" : "false")
      << ", \"converged_step\": "
      << (run.converged_step ? std::to_string(*run.converged_step) : "null")
      << ",\n \"final_position_error_m\": " << JsonNumber(final_error.position_m, 4)
      << ", \"final_heading_error_deg\": " << JsonNumber(RadToDeg(final_error.heading), 3)
      << ",\n \"mean_position_error_after_convergence_m\": "
      << (run.mean_position_error_after_convergence_m
              ? JsonNumber(*run.mean_position_error_after_convergence_m, 4)
              : "null")
      << ",\n \"ms_per_step\": {\"render\": " << JsonNumber(run.render_ms, 1)
      << ", \"detect\": " << JsonNumber(run.detect_ms, 1)
      << ", \"localize\": " << JsonNumber(run.localize_ms, 1)
      << "},\n \"first_frame\": " << result.first_frame
      << ", \"succeeded\": " << (run.succeeded() ? "true" : "false");
  if (result.kidnap_step) {
    out << ", \"kidnap_step\": " << *result.kidnap_step << ", \"reconverged_step\": "
        << (run.reconverged_step ? std::to_string(*run.reconverged_step) : "null");
  }
  out << "}\n";
  return out.str();
}

std::string ErrorsCsv(const DetectorRun& run) {
  std::ostringstream out;
  out << "step,position_error_m,heading_error_deg,num_modes,frame,est_x_m,est_y_m,est_yaw_deg,"
         "true_x_m,true_y_m,true_yaw_deg\n"
      << std::fixed;
  for (const StepRecord& r : run.steps) {
    out << r.step << "," << std::setprecision(4) << r.error.position_m << ","
        << std::setprecision(3) << RadToDeg(r.error.heading) << "," << r.num_modes << "," << r.frame
        << "," << std::setprecision(4) << r.estimate.x << "," << r.estimate.y << ","
        << std::setprecision(3) << RadToDeg(r.estimate.yaw) << "," << std::setprecision(4)
        << r.truth.x << "," << r.truth.y << "," << std::setprecision(3) << RadToDeg(r.truth.yaw)
        << "\n";
  }
  return out.str();
}

namespace {

void WriteOutputFiles(const ClosedLoopResult& result, int run_index, const fs::path& dir) {
  const DetectorRun& run = result.runs.at(run_index);
  fs::create_directories(dir / "report");
  WriteTextFile(dir / "errors.csv", ErrorsCsv(run));
  std::vector<StampedPose> truth, estimate;
  for (const StepRecord& r : run.steps) {
    truth.push_back({r.timestamp, r.truth});
    estimate.push_back({r.timestamp, r.estimate});
  }
  WriteTextFile(dir / "trajectory_gt.txt", GroundTruthToTum(truth, result.camera_height));
  WriteTextFile(dir / "trajectory_est.txt", GroundTruthToTum(estimate, result.camera_height));
  WriteReport(result, run_index, dir / "report");
  WriteTextFile(dir / "report.html", RunReportHtml(result, run_index, dir / "report"));
  WriteTextFile(dir / "metrics.json", MetricsJson(result, run_index));
}

}  // namespace

void WriteClosedLoopOutputs(const ClosedLoopResult& result, int run_index, const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(Problem{.key = "--out",
                             .value = dir.string(),
                             .expected = "a folder to write into (this is a file)"});
  }
  std::optional<internal::PartialFolder> partial;
  try {
    partial.emplace(dir);
  } catch (const std::runtime_error& e) {
    throw InputError(Problem{.key = "--out",
                             .value = dir.string(),
                             .expected = std::string("a folder that can be created: ") + e.what()});
  }
  WriteOutputFiles(result, run_index, partial->path());
  if (!fs::exists(dir, ec) || fs::is_empty(dir, ec)) {
    partial->Publish(dir, /*replace=*/false, dir.string());
  } else {
    partial->MergeInto(dir, "metrics.json", dir.string());
  }
}

}  // namespace semloc::harness
