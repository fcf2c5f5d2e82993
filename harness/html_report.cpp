#include "harness/html_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/angles.h"
#include "harness/loop_outputs.h"
#include "localization/metrics.h"

namespace semloc::harness {

namespace fs = std::filesystem;

namespace {

constexpr char kStyle[] = R"(
body { font-family: sans-serif; margin: 2em auto; max-width: 1100px; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.15em; margin-top: 1.6em; }
.verdict { padding: 0.6em 1em; border-radius: 4px; font-weight: bold; }
.ok { background: #dff3df; } .bad { background: #f8dede; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
th { background: #f2f2f2; } td.key { text-align: left; font-family: monospace; }
img { max-width: 100%; border: 1px solid #ddd; }
svg text { font-size: 11px; }
)";

std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// A PNG file as an <img> with a data URI, or "" if the file does not exist.
std::string EmbeddedPicture(const fs::path& path, const std::string& caption) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return "";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) throw std::runtime_error("cannot read " + path.string());
  return "<figure><img alt=\"" + HtmlEscape(caption) + "\" src=\"data:image/png;base64," +
         Base64(bytes.str()) + "\"><figcaption>" + HtmlEscape(caption) + "</figcaption></figure>\n";
}

void AppendMetricRows(const std::string& prefix, const nlohmann::ordered_json& object,
                      std::string& rows) {
  for (const auto& [key, value] : object.items()) {
    if (value.is_object()) {
      AppendMetricRows(prefix + key + ".", value, rows);
      continue;
    }
    const std::string shown = value.is_string() ? value.get<std::string>() : value.dump();
    rows += "<tr><td class=\"key\">" + HtmlEscape(prefix + key) + "</td><td>" + HtmlEscape(shown) +
            "</td></tr>\n";
  }
}

// metrics.json's fields, nested ones as dotted keys (ms_per_step.render).
std::string MetricsTable(const std::string& metrics_json) {
  std::string rows;
  AppendMetricRows("", nlohmann::ordered_json::parse(metrics_json), rows);
  return "<table id=\"metrics\">\n" + rows + "</table>\n";
}

std::string StepsTable(const DetectorRun& run) {
  std::ostringstream out;
  out << "<table id=\"steps\">\n<tr><th>step</th><th>frame</th><th>position error (m)</th>"
         "<th>heading error (deg)</th><th>modes</th><th>estimate x, y, yaw</th>"
         "<th>truth x, y, yaw</th></tr>\n";
  for (const StepRecord& r : run.steps) {
    out << "<tr><td>" << r.step << "</td><td>" << r.frame << "</td><td>"
        << Fixed(r.error.position_m, 3) << "</td><td>" << Fixed(RadToDeg(r.error.heading), 1)
        << "</td><td>" << r.num_modes << "</td><td>" << Fixed(r.estimate.x, 2) << ", "
        << Fixed(r.estimate.y, 2) << ", " << Fixed(RadToDeg(r.estimate.yaw), 1) << "</td><td>"
        << Fixed(r.truth.x, 2) << ", " << Fixed(r.truth.y, 2) << ", "
        << Fixed(RadToDeg(r.truth.yaw), 1) << "</td></tr>\n";
  }
  out << "</table>\n";
  return out.str();
}

std::string Verdict(const ClosedLoopResult& result, const DetectorRun& run) {
  const localization::PoseError e = run.final_error();
  std::ostringstream out;
  out << "<p class=\"verdict " << (run.succeeded() ? "ok" : "bad") << "\">"
      << (run.succeeded() ? "Localized" : "Not localized") << ": ";
  if (run.converged_step) {
    out << "converged at step " << *run.converged_step << " of " << run.steps.size();
  } else {
    out << "did not converge in " << run.steps.size() << " steps";
  }
  out << "; final error " << Fixed(e.position_m, 2) << " m, " << Fixed(RadToDeg(e.heading), 1)
      << "&deg;";
  if (result.kidnap_step) {
    out << "; kidnapped at step " << *result.kidnap_step << ", "
        << (run.reconverged_step ? "reconverged at step " + std::to_string(*run.reconverged_step)
                                 : std::string("never reconverged"));
  }
  out << "</p>\n";
  return out.str();
}

}  // namespace

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// By hand: none of the project's libraries exposes base64 (OpenCV's is internal), and it is a
// dozen lines.
std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) {
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 0x3f] : '=';
    }
  }
  return out;
}

std::string ErrorPlotSvg(const DetectorRun& run) {
  constexpr double kWidth = 900, kHeight = 300, kLeft = 55, kRight = 55, kTop = 15, kBottom = 35;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  const localization::ConvergenceCriteria limits;
  double largest_m = limits.max_position_m * 2.0;
  for (const StepRecord& r : run.steps) largest_m = std::max(largest_m, r.error.position_m);
  // Four ticks of a round step: 0.5, 1, 2, 2.5, 5 times a power of ten.
  const double decade = std::pow(10.0, std::floor(std::log10(largest_m / 4.0)));
  double tick_m = decade;
  for (const double f : {0.5, 1.0, 2.0, 2.5, 5.0, 10.0}) {
    tick_m = f * decade;
    if (4.0 * tick_m >= largest_m) break;
  }
  const double max_m = 4.0 * tick_m;
  const double max_deg = 180.0;
  const int n = static_cast<int>(run.steps.size());
  auto x_of = [&](int step) { return kLeft + plot_w * (n > 1 ? (step - 1.0) / (n - 1.0) : 0.5); };
  auto y_of = [&](double value, double max) { return kTop + plot_h * (1.0 - value / max); };
  std::ostringstream svg;
  svg << std::fixed << std::setprecision(1) << "<svg id=\"error-plot\" width=\"" << kWidth
      << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
      << "\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\">\n"
      << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\""
      << plot_h << "\" fill=\"none\" stroke=\"#999\"/>\n";
  for (int tick = 0; tick <= 4; ++tick) {
    const double y = kTop + plot_h * tick / 4.0;
    svg << "<text x=\"" << kLeft - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
        << Fixed(max_m * (4 - tick) / 4.0, 1) << "</text><text x=\"" << kLeft + plot_w + 6
        << "\" y=\"" << y + 4 << "\">" << Fixed(max_deg * (4 - tick) / 4.0, 0) << "</text>\n";
  }
  svg << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kHeight - 6
      << "\" text-anchor=\"middle\">step (1.." << n
      << "); blue: position error (m, left), orange: heading error (deg, right); dashed: the "
         "convergence limits</text>\n";
  svg << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plot_w << "\" y1=\""
      << y_of(limits.max_position_m, max_m) << "\" y2=\"" << y_of(limits.max_position_m, max_m)
      << "\" stroke=\"#1f77b4\" stroke-dasharray=\"4 3\"/>\n<line x1=\"" << kLeft << "\" x2=\""
      << kLeft + plot_w << "\" y1=\"" << y_of(RadToDeg(limits.max_heading), max_deg) << "\" y2=\""
      << y_of(RadToDeg(limits.max_heading), max_deg)
      << "\" stroke=\"#ff7f0e\" stroke-dasharray=\"4 3\"/>\n";
  std::ostringstream position, heading;
  position << std::fixed << std::setprecision(1);
  heading << std::fixed << std::setprecision(1);
  for (const StepRecord& r : run.steps) {
    position << x_of(r.step) << "," << y_of(r.error.position_m, max_m) << " ";
    heading << x_of(r.step) << "," << y_of(RadToDeg(r.error.heading), max_deg) << " ";
  }
  svg << "<polyline class=\"position\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" "
         "points=\""
      << position.str()
      << "\"/>\n<polyline class=\"heading\" fill=\"none\" stroke=\"#ff7f0e\" "
         "stroke-width=\"1.5\" points=\""
      << heading.str() << "\"/>\n";
  if (run.converged_step) {
    svg << "<line x1=\"" << x_of(*run.converged_step) << "\" x2=\"" << x_of(*run.converged_step)
        << "\" y1=\"" << kTop << "\" y2=\"" << kTop + plot_h
        << "\" stroke=\"#2ca02c\"><title>converged at step " << *run.converged_step
        << "</title></line>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string RunReportHtml(const ClosedLoopResult& result, int run_index,
                          const fs::path& pictures_dir) {
  const DetectorRun& run = result.runs.at(run_index);
  const std::string title = "semloc run: " + result.scene_name + ", " + run.detector + " / " +
                            ToString(result.localizer) + ", seed " + std::to_string(result.seed);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << HtmlEscape(title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>"
       << HtmlEscape(title) << "</h1>\n"
       << Verdict(result, run) << "<h2>Errors per step</h2>\n"
       << ErrorPlotSvg(run) << "<h2>Metrics (metrics.json)</h2>\n"
       << MetricsTable(MetricsJson(result, run_index)) << "<h2>Pictures</h2>\n"
       << EmbeddedPicture(pictures_dir / "map_steps.png",
                          "Floor plan, landmarks, particles and poses at the snapshot steps")
       << EmbeddedPicture(pictures_dir / "heatmaps.png", "Observed and expected heatmaps at step " +
                                                             std::to_string(run.heatmap_step))
       << EmbeddedPicture(pictures_dir / "errors.png", "Position and heading errors")
       << "<h2>Steps (errors.csv)</h2>\n<details><summary>" << run.steps.size()
       << " steps</summary>\n"
       << StepsTable(run) << "</details>\n</body>\n</html>\n";
  return html.str();
}

}  // namespace semloc::harness
