#include "harness/internal/detect_eval_picture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/opencv_bridge.h"

namespace semloc::harness::internal {

namespace fs = std::filesystem;

// Seed 000 Fig. 3-4 style picture of one frame: per class, the panorama with its 2D heatmap
// overlaid (half size), and below it the 1D heatmap with the true bearings marked (green:
// counted landmarks, grey: visible but too far or too occluded to count).
void WriteDetectEvalPicture(const fs::path& path, const Panorama& panorama,
                            const detection::SoftDetection& detection,
                            const std::vector<std::vector<detection::LandmarkTruth>>& truths,
                            const std::vector<BearingHeatmap>& soft,
                            const std::vector<detection::ElevationBand>& bands,
                            const std::vector<BearingHeatmap>* hard) {
  const int w = panorama.camera.width / 2, h = panorama.camera.height / 2, plot_h = 90;
  cv::Mat rgb = cv_bridge::AsMat(panorama.rgb), bgr, small;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::resize(bgr, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat canvas(static_cast<int>(detection.classes.size()) * (h + plot_h), w, CV_8UC3,
                 cv::Scalar(255, 255, 255));
  for (size_t k = 0; k < detection.classes.size(); ++k) {
    const auto& maps = detection.classes[k];
    const int top = static_cast<int>(k) * (h + plot_h);
    cv::Mat heat8, heat_big, coloured, blended;
    cv_bridge::AsMat(maps.heatmap).convertTo(heat8, CV_8U, 255.0);
    cv::resize(heat8, heat_big, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
    cv::applyColorMap(heat_big, coloured, cv::COLORMAP_JET);
    cv::addWeighted(small, 0.5, coloured, 0.5, 0.0, blended);
    // The rows the 1D heatmap takes its maxima from, between the two white lines.
    for (double elevation : {bands[k].min_elevation, bands[k].max_elevation}) {
      const double y = panorama.camera.YOfElevation(
          std::clamp(elevation, panorama.camera.min_elevation, panorama.camera.max_elevation));
      const int row = std::clamp(static_cast<int>(y / 2.0), 0, h - 1);
      cv::line(blended, cv::Point(0, row), cv::Point(w - 1, row), cv::Scalar(255, 255, 255), 1);
    }
    blended.copyTo(canvas(cv::Rect(0, top, w, h)));
    cv::putText(canvas, maps.class_name, cv::Point(6, top + 18), cv::FONT_HERSHEY_SIMPLEX, 0.55,
                cv::Scalar(255, 255, 255), 2);
    const int base = top + h + plot_h - 6, span = plot_h - 14;
    auto x_of = [&](double bearing) {
      return static_cast<int>(panorama.camera.XOfBearing(bearing) / 2.0);
    };
    for (const auto& t : truths[k]) {
      cv::line(canvas, cv::Point(x_of(t.bearing), base), cv::Point(x_of(t.bearing), base - span),
               t.eligible ? cv::Scalar(0, 170, 0) : cv::Scalar(170, 170, 170), 2);
    }
    auto draw = [&](const BearingHeatmap& map, cv::Scalar colour) {
      std::vector<std::pair<int, int>> points;
      for (int bin = 0; bin < map.num_bins(); ++bin) {
        points.push_back({x_of(map.BearingOfBin(bin)),
                          base - static_cast<int>(std::lround(map.values[bin] * span))});
      }
      std::sort(points.begin(), points.end());
      for (size_t i = 1; i < points.size(); ++i) {
        cv::line(canvas, cv::Point(points[i - 1].first, points[i - 1].second),
                 cv::Point(points[i].first, points[i].second), colour, 1);
      }
    };
    if (hard) draw((*hard)[k], cv::Scalar(0, 0, 220));
    draw(soft[k], cv::Scalar(0, 0, 0));
    cv::line(canvas, cv::Point(0, base), cv::Point(w - 1, base), cv::Scalar(120, 120, 120), 1);
  }
  if (!cv::imwrite(path.string(), canvas))
    throw std::runtime_error("cannot write " + path.string());
}

}  // namespace semloc::harness::internal
