#include "detection/templates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/opencv_bridge.h"

namespace semloc::detection {

ImageRgb8 ReadTemplateImage(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(Problem{.file = path.string(), .expected = "template image not found"});
  }
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) {
    throw InputError(Problem{.file = path.string(),
                             .expected = "cannot decode the file as an image (PNG, JPEG, ...)"});
  }
  const char* depth_names[] = {"8-bit",          "8-bit signed", "16-bit",       "16-bit signed",
                               "32-bit integer", "32-bit float", "64-bit float", "16-bit float"};
  if (image.depth() != CV_8U) {
    throw InputError(Problem{.file = path.string(),
                             .value = std::string(depth_names[image.depth()]) + " image",
                             .expected = "expected an 8-bit RGB template"});
  }
  if (image.channels() != 3 && image.channels() != 4) {
    throw InputError(
        Problem{.file = path.string(),
                .value = std::to_string(image.channels()) + "-channel (grey-scale) image",
                .expected = "expected an 8-bit RGB template"});
  }
  cv::Mat rgb;
  cv::cvtColor(image, rgb, image.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
  return cv_bridge::FromMat<std::uint8_t>(rgb);
}

ImageRgb8 ReadTemplateMask(const std::filesystem::path& path) {
  ReadTemplateImage(path);  // the same checks and messages.
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.channels() != 4) return {};
  cv::Mat alpha;
  cv::extractChannel(image, alpha, 3);
  return cv_bridge::FromMat<std::uint8_t>(alpha);
}

void WriteTemplateImage(const std::filesystem::path& path, const SoftTemplate& t) {
  cv::Mat bgr;
  cv::cvtColor(cv_bridge::AsMat(t.image), bgr, cv::COLOR_RGB2BGR);
  if (!t.mask.empty()) {
    cv::Mat bgra;
    std::vector<cv::Mat> planes;
    cv::split(bgr, planes);
    planes.push_back(cv_bridge::AsMat(t.mask).clone());
    cv::merge(planes, bgra);
    bgr = bgra;
  }
  if (!cv::imwrite(path.string(), bgr)) throw std::runtime_error("cannot write " + path.string());
}

std::vector<SoftTemplate> ReadTemplates(const std::filesystem::path& dir,
                                        const std::vector<std::string>& class_names) {
  std::vector<SoftTemplate> templates;
  std::vector<Problem> problems;
  for (size_t i = 0; i < class_names.size(); ++i) {
    try {
      const std::filesystem::path path = dir / (class_names[i] + ".png");
      templates.push_back({class_names[i], static_cast<int>(i) + 1, ReadTemplateImage(path),
                           ReadTemplateMask(path)});
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return templates;
}

ElevationBand ElevationBandOfHeights(const ClassHeightRange& heights, double camera_height_m,
                                     double near_m, double far_m, double margin) {
  std::vector<Problem> problems;
  if (!(heights.min_centre_m <= heights.max_centre_m) || !std::isfinite(heights.min_centre_m) ||
      !std::isfinite(heights.max_centre_m)) {
    problems.push_back({.key = "ClassHeightRange",
                        .value = std::to_string(heights.min_centre_m) + ".." +
                                 std::to_string(heights.max_centre_m),
                        .expected = "expected finite min_centre_m <= max_centre_m"});
  }
  if (!(near_m > 0.0 && near_m <= far_m && std::isfinite(far_m))) {
    problems.push_back({.key = "near_m, far_m",
                        .value = std::to_string(near_m) + ", " + std::to_string(far_m),
                        .expected = "expected 0 < near_m <= far_m, finite"});
  }
  if (!(margin >= 0.0 && std::isfinite(margin) && std::isfinite(camera_height_m))) {
    problems.push_back({.key = "margin",
                        .value = std::to_string(margin),
                        .expected = "expected a finite margin >= 0 and camera height"});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  // atan2(dz, r) is monotonic in dz and in r for a fixed sign of dz, so the extremes are at the
  // corners of the (height, distance) box.
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (double z : {heights.min_centre_m, heights.max_centre_m}) {
    for (double r : {near_m, far_m}) {
      const double elevation = std::atan2(z - camera_height_m, r);
      low = std::min(low, elevation), high = std::max(high, elevation);
    }
  }
  return {low - margin, high + margin};
}

BearingHeatmap BandedBearingHeatmap(const ClassHeatmaps& maps, const PanoramaCamera& camera,
                                    int block_px, const ElevationBand& band, int num_bins) {
  const ImageF32& heat = maps.heatmap;
  if (block_px < 1 || heat.empty() || heat.channels != 1 ||
      heat.width != std::lround(static_cast<double>(camera.width) / block_px) ||
      heat.height != camera.height / block_px || num_bins < 1) {
    throw InputError(Problem{
        .key = "heatmap of " + maps.class_name,
        .value = std::to_string(heat.width) + "x" + std::to_string(heat.height) + ", block " +
                 std::to_string(block_px) + " px, " + std::to_string(num_bins) + " bins",
        .expected = "expected the block grid of the camera's " + std::to_string(camera.width) +
                    "x" + std::to_string(camera.height) + " px and at least one bin"});
  }
  std::vector<float> columns(heat.width, 0.0f);
  for (int y = 0; y < heat.height; ++y) {
    // Level-1 block rows are block_px panorama rows each (SoftDetector's base grid).
    const double elevation = camera.ElevationOfY((y + 0.5) * block_px);
    if (elevation < band.min_elevation || elevation > band.max_elevation) continue;
    const float* row = &heat.data[static_cast<size_t>(y) * heat.width];
    for (int x = 0; x < heat.width; ++x) columns[x] = std::max(columns[x], row[x]);
  }
  return ColumnsToBearingHeatmap(columns, camera, maps.class_id, num_bins);
}

}  // namespace semloc::detection
