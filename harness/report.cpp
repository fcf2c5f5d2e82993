#include "harness/report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/angles.h"

namespace semloc::harness {
namespace {

namespace fs = std::filesystem;

// Class colours (BGR), cycled.
const cv::Scalar kClassColours[] = {{0, 140, 255}, {180, 0, 180}, {0, 160, 0},
                                    {200, 120, 0}, {0, 0, 200},   {120, 120, 0}};
const cv::Scalar kTruth(0, 170, 0);
const cv::Scalar kEstimate(0, 0, 230);
const cv::Scalar kParticle(200, 80, 20);
const cv::Scalar kText(30, 30, 30);

cv::Scalar ClassColour(int class_id) { return kClassColours[(class_id - 1) % 6]; }

void WritePng(const fs::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) throw std::runtime_error("cannot write " + path.string());
}

void Text(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.5) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kText, 1, cv::LINE_AA);
}

std::string Fixed(double value, int precision) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

// Maps world metres to panel pixels (y up in the world, down in the image).
struct MapFrame {
  Eigen::Vector2d min, max;
  double px_per_m = 10.0;
  int margin = 20;
  int width() const { return static_cast<int>((max.x() - min.x()) * px_per_m) + 2 * margin; }
  int height() const { return static_cast<int>((max.y() - min.y()) * px_per_m) + 2 * margin + 20; }
  cv::Point operator()(double x, double y) const {
    return {margin + static_cast<int>(std::lround((x - min.x()) * px_per_m)),
            20 + margin + static_cast<int>(std::lround((max.y() - y) * px_per_m))};
  }
};

void DrawPose(cv::Mat& image, const MapFrame& frame, const Pose2& pose, const cv::Scalar& colour) {
  const cv::Point p = frame(pose.x, pose.y);
  const cv::Point q = frame(pose.x + 2.0 * std::cos(pose.yaw), pose.y + 2.0 * std::sin(pose.yaw));
  cv::circle(image, p, 6, colour, 2, cv::LINE_AA);
  cv::line(image, p, q, colour, 2, cv::LINE_AA);
}

cv::Mat MapPanel(const ClosedLoopResult& result, const DetectorRun& run,
                 const ParticleSnapshot& snapshot) {
  const localization::FloorPlan& plan = result.floor_plan;
  MapFrame frame{plan.floor_min(), plan.floor_max()};
  frame.px_per_m = std::clamp(900.0 / (frame.max.x() - frame.min.x()), 4.0, 60.0);
  cv::Mat image(frame.height(), frame.width(), CV_8UC3, cv::Scalar(255, 255, 255));
  // Occupied cells, by sampling cell centres.
  const double cell = plan.resolution_m();
  for (int r = 0; r < plan.rows(); ++r) {
    for (int c = 0; c < plan.cols(); ++c) {
      const double x = plan.floor_min().x() + (c + 0.5) * cell;
      const double y = plan.floor_min().y() + (r + 0.5) * cell;
      if (plan.IsFree({x, y})) continue;
      cv::rectangle(image, frame(x - 0.5 * cell, y + 0.5 * cell),
                    frame(x + 0.5 * cell, y - 0.5 * cell), cv::Scalar(170, 170, 170), cv::FILLED);
    }
  }
  // Particles: at most 4000 drawn, evenly spaced in index (their order is random).
  const size_t count = snapshot.poses.size();
  const size_t stride = std::max<size_t>(1, count / 4000);
  for (size_t i = 0; i < count; i += stride) {
    cv::circle(image, frame(snapshot.poses[i].x, snapshot.poses[i].y), 1, kParticle, cv::FILLED);
  }
  for (const Landmark& l : result.map.landmarks) {
    const cv::Point p = frame(l.xyz_world.x(), l.xyz_world.y());
    cv::rectangle(image, p - cv::Point(4, 4), p + cv::Point(4, 4), ClassColour(l.class_id),
                  cv::FILLED);
  }
  // The true path up to this step, then the poses.
  for (size_t i = 1; i < run.steps.size() && static_cast<int>(i) < snapshot.step; ++i) {
    if (run.steps[i].kidnapped) continue;
    cv::line(image, frame(run.steps[i - 1].truth.x, run.steps[i - 1].truth.y),
             frame(run.steps[i].truth.x, run.steps[i].truth.y), kTruth, 2, cv::LINE_AA);
  }
  const StepRecord& record = run.steps.at(snapshot.step - 1);
  DrawPose(image, frame, record.truth, kTruth);
  DrawPose(image, frame, record.estimate, kEstimate);
  Text(image,
       "step " + std::to_string(snapshot.step) + ": error " + Fixed(record.error.position_m, 2) +
           " m, " + Fixed(RadToDeg(record.error.heading), 1) + " deg, " +
           std::to_string(record.num_modes) + " modes" +
           (count ? ", " + std::to_string(count) + " particles" : ""),
       {frame.margin, 24});
  return image;
}

cv::Mat Legend(const ClosedLoopResult& result, int width) {
  cv::Mat image(30, width, CV_8UC3, cv::Scalar(255, 255, 255));
  int x = 10;
  auto item = [&](const cv::Scalar& colour, const std::string& label) {
    cv::rectangle(image, {x, 10}, {x + 12, 22}, colour, cv::FILLED);
    Text(image, label, {x + 16, 21});
    x += 24 + 9 * static_cast<int>(label.size());
  };
  item(kTruth, "truth");
  item(kEstimate, "estimate");
  item(kParticle, "particles");
  for (size_t c = 0; c < result.map.class_names.size(); ++c) {
    item(ClassColour(static_cast<int>(c) + 1), result.map.class_names[c]);
  }
  return image;
}

void WriteMapSteps(const ClosedLoopResult& result, const DetectorRun& run, const fs::path& path) {
  std::vector<cv::Mat> panels;
  for (const ParticleSnapshot& s : run.snapshots) panels.push_back(MapPanel(result, run, s));
  if (panels.empty()) return;
  // Two panels per row.
  std::vector<cv::Mat> rows;
  for (size_t i = 0; i < panels.size(); i += 2) {
    cv::Mat row;
    if (i + 1 < panels.size()) {
      cv::hconcat(panels[i], panels[i + 1], row);
    } else if (panels.size() > 1) {
      cv::Mat blank(panels[i].size(), panels[i].type(), cv::Scalar(255, 255, 255));
      cv::hconcat(panels[i], blank, row);
    } else {
      row = panels[i];
    }
    rows.push_back(row);
  }
  rows.push_back(Legend(result, rows.front().cols));
  cv::Mat image;
  cv::vconcat(rows, image);
  WritePng(path, image);
}

// A line plot of `values` (one per step) into the box of `image`, y from 0 to y_max.
void Plot(cv::Mat& image, const cv::Rect& box, const std::vector<double>& values, double y_max,
          double limit, const std::string& title, const cv::Scalar& colour) {
  cv::rectangle(image, box, cv::Scalar(120, 120, 120), 1);
  const int n = static_cast<int>(values.size());
  auto point = [&](double i, double v) {
    const double fx = n > 1 ? i / (n - 1) : 0.5;
    const double fy = std::clamp(v / y_max, 0.0, 1.0);
    return cv::Point(box.x + static_cast<int>(fx * box.width),
                     box.y + box.height - static_cast<int>(fy * box.height));
  };
  cv::line(image, point(0, limit), point(n - 1, limit), cv::Scalar(0, 150, 255), 1, cv::LINE_AA);
  for (int i = 1; i < n; ++i) {
    cv::line(image, point(i - 1, values[i - 1]), point(i, values[i]), colour, 2, cv::LINE_AA);
  }
  Text(image, title, {box.x + 5, box.y + 16});
  Text(image, Fixed(y_max, y_max < 10 ? 1 : 0), {box.x - 38, box.y + 10}, 0.4);
  Text(image, "0", {box.x - 14, box.y + box.height}, 0.4);
  Text(image, "1", {box.x, box.y + box.height + 16}, 0.4);
  Text(image, std::to_string(n), {box.x + box.width - 12, box.y + box.height + 16}, 0.4);
}

void WriteErrors(const ClosedLoopResult& result, const DetectorRun& run, const fs::path& path) {
  std::vector<double> position, heading;
  for (const StepRecord& r : run.steps) {
    position.push_back(r.error.position_m);
    heading.push_back(RadToDeg(r.error.heading));
  }
  const double p_max = std::max(2.0, *std::max_element(position.begin(), position.end()));
  const double h_max = std::max(20.0, *std::max_element(heading.begin(), heading.end()));
  cv::Mat image(480, 800, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(image,
       result.scene_name + ", " + run.detector + " + " + ToString(result.localizer) + ", seed " +
           std::to_string(result.seed) + ": converged at step " +
           (run.converged_step ? std::to_string(*run.converged_step) : "never"),
       {50, 20});
  Plot(image, {50, 40, 720, 170}, position, p_max, 1.0, "position error (m); limit 1 m; step on x",
       kEstimate);
  Plot(image, {50, 270, 720, 170}, heading, h_max, 10.0, "heading error (deg); limit 10 deg",
       kParticle);
  if (run.converged_step) {
    const int n = static_cast<int>(run.steps.size());
    const int x = 50 + (n > 1 ? (*run.converged_step - 1) * 720 / (n - 1) : 360);
    cv::line(image, {x, 40}, {x, 440}, kTruth, 1, cv::LINE_AA);
  }
  WritePng(path, image);
}

void WriteHeatmaps(const ClosedLoopResult& result, const DetectorRun& run, const fs::path& path) {
  const int classes = static_cast<int>(result.map.class_names.size());
  const int row_h = 110, width = 900, left = 130;
  cv::Mat image(40 + classes * row_h, width, CV_8UC3, cv::Scalar(255, 255, 255));
  Text(image,
       "step " + std::to_string(run.heatmap_step) + ": observed (" + run.detector +
           ", blue) vs expected at the true pose (eq. 7, red); bearing -180..180 deg",
       {10, 22});
  auto curve = [&](const BearingHeatmap& h, const cv::Rect& box, const cv::Scalar& colour) {
    const int n = h.num_bins();
    for (int i = 1; i < n; ++i) {
      auto p = [&](int b) {
        return cv::Point(box.x + b * box.width / std::max(1, n - 1),
                         box.y + box.height - static_cast<int>(h.values[b] * box.height));
      };
      cv::line(image, p(i - 1), p(i), colour, 1, cv::LINE_AA);
    }
  };
  for (int c = 1; c <= classes; ++c) {
    const cv::Rect box(left, 40 + (c - 1) * row_h + 10, width - left - 20, row_h - 25);
    cv::rectangle(image, box, cv::Scalar(200, 200, 200), 1);
    cv::line(image, {box.x + box.width / 2, box.y}, {box.x + box.width / 2, box.y + box.height},
             cv::Scalar(220, 220, 220), 1);
    Text(image, result.map.class_names[c - 1], {10, box.y + box.height / 2});
    for (const BearingHeatmap& h : run.expected_heatmaps) {
      if (h.class_id == c) curve(h, box, kEstimate);
    }
    for (const BearingHeatmap& h : run.observed_heatmaps) {
      if (h.class_id == c) curve(h, box, kParticle);
    }
  }
  WritePng(path, image);
}

}  // namespace

void WriteReport(const ClosedLoopResult& result, int run_index, const fs::path& dir) {
  const DetectorRun& run = result.runs.at(run_index);
  if (run.steps.empty()) return;
  fs::create_directories(dir);
  WriteMapSteps(result, run, dir / "map_steps.png");
  WriteErrors(result, run, dir / "errors.png");
  WriteHeatmaps(result, run, dir / "heatmaps.png");
}

}  // namespace semloc::harness
