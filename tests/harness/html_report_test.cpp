#include "harness/html_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "core/angles.h"

namespace semloc::harness {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A run of `n` steps whose position error falls from n - 1 metres to 0 and whose heading error
// is 90 degrees throughout.
ClosedLoopResult ReportRun(int n) {
  ClosedLoopResult result;
  result.scene_name = "hall <B>";
  result.seed = 7;
  result.num_particles = 100;
  DetectorRun run;
  run.detector = "oracle";
  for (int k = 1; k <= n; ++k) {
    StepRecord r;
    r.step = k;
    r.frame = k - 1;
    r.error = {.position_m = static_cast<double>(n - k), .heading = DegToRad(90.0)};
    r.truth = {static_cast<double>(k), 0.0, 0.0};
    r.estimate = {static_cast<double>(k), static_cast<double>(n - k), 0.0};
    run.steps.push_back(r);
  }
  result.runs.push_back(run);
  return result;
}

// The (x, y) pairs of the polyline with class `name`.
std::vector<std::pair<double, double>> PolylinePoints(const std::string& svg,
                                                      const std::string& name) {
  const std::regex line("<polyline class=\"" + name + "\"[^>]*points=\"([^\"]*)\"");
  std::smatch m;
  if (!std::regex_search(svg, m, line)) return {};
  std::vector<std::pair<double, double>> points;
  std::istringstream in(m[1].str());
  std::string pair;
  while (in >> pair) {
    const size_t comma = pair.find(',');
    points.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return points;
}

TEST(Base64, EncodesTheRfc4648TestVectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlEscape, EscapesMarkupAndQuotes) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

TEST(ErrorPlotSvg, HasOnePointPerStepOnBothCurves) {
  const ClosedLoopResult result = ReportRun(12);
  const std::string svg = ErrorPlotSvg(result.runs[0]);
  EXPECT_EQ(PolylinePoints(svg, "position").size(), 12u);
  EXPECT_EQ(PolylinePoints(svg, "heading").size(), 12u);
}

TEST(ErrorPlotSvg, PlacesErrorsOnTheirAxes) {
  // Plot area y from 15 (top) to 265 (bottom); the position axis reaches 20 m (four ticks of
  // 5 m, the first round step that holds 11 m), the heading axis 180 degrees.
  const std::string svg = ErrorPlotSvg(ReportRun(12).runs[0]);
  const auto position = PolylinePoints(svg, "position");
  const auto heading = PolylinePoints(svg, "heading");
  EXPECT_NEAR(position.front().second, 127.5, 0.05);  // 11 m.
  EXPECT_NEAR(position.back().second, 265.0, 0.05);   // 0 m at the bottom.
  EXPECT_NEAR(heading.front().second, 140.0, 0.05);   // 90 deg half-way.
  EXPECT_NEAR(position.front().first, 55.0, 0.05);
  EXPECT_NEAR(position.back().first, 845.0, 0.05);
}

TEST(RunReportHtml, IsOnePageWithTheMetricsAndNoOutsideReferences) {
  const std::string html = RunReportHtml(ReportRun(5), 0, "/nonexistent/pictures");
  EXPECT_THAT(html, HasSubstr("<!DOCTYPE html>"));
  EXPECT_THAT(html, HasSubstr("hall &lt;B&gt;"));
  EXPECT_THAT(html, Not(HasSubstr("hall <B>")));
  EXPECT_THAT(html, HasSubstr("<td class=\"key\">final_position_error_m</td><td>0.0</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"key\">ms_per_step.render</td><td>0.0</td>"));
  EXPECT_THAT(html, HasSubstr("Not localized"));
  EXPECT_THAT(html, Not(HasSubstr("<img")));  // no pictures in that folder.
  EXPECT_THAT(html, Not(HasSubstr("src=\"http")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("<script")));
}

}  // namespace
}  // namespace semloc::harness
