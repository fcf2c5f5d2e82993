#include "depth/baselines.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/validation.h"

namespace semloc::depth {
namespace {

void CheckGuide(const ImageRgb8& rgb, const SparseDepth& depth) {
  ThrowIfInvalid(depth.Validate());
  if (rgb.width != depth.width || rgb.height != depth.height || rgb.channels != 3) {
    throw InputError("upsampling: image is " + std::to_string(rgb.width) + "x" +
                     std::to_string(rgb.height) + "x" + std::to_string(rgb.channels) +
                     "; expected RGB of the depth's " + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height));
  }
}

}  // namespace

std::string FilterOptions::Validate() const {
  std::string v;
  const std::string p = "FilterOptions";
  RequireFinite(v, radius_px >= 1, p, "radius_px", radius_px, ">= 1 (pixels)");
  RequireFinite(v, guided_radius_px >= 1, p, "guided_radius_px", guided_radius_px, ">= 1 (pixels)");
  RequireFinite(v, sigma_colour > 0.0, p, "sigma_colour", sigma_colour, "> 0");
  RequireFinite(v, sigma_space_px > 0.0, p, "sigma_space_px", sigma_space_px, "> 0 (pixels)");
  RequireFinite(v, guided_eps > 0.0, p, "guided_eps", guided_eps, "> 0");
  return v;
}

Image<float> InterpolateLinear(const SparseDepth& depth) {
  Image<float> out = InterpolateNearest(depth);  // validates; fills outside the triangles.
  const int w = depth.width;
  cv::Subdiv2D subdiv(cv::Rect(0, 0, w, depth.height));
  std::vector<cv::Point2f> points;
  for (int p : depth.pixels)
    points.emplace_back(static_cast<float>(p % w), static_cast<float>(p / w));
  subdiv.insert(points);
  // Triangle corners are measured pixels (integer coordinates); the frame Subdiv2D adds lies
  // outside the image and maps to none.
  std::vector<int> measurement_of_pixel(static_cast<size_t>(w) * depth.height, -1);
  for (size_t m = 0; m < depth.pixels.size(); ++m) {
    measurement_of_pixel[depth.pixels[m]] = static_cast<int>(m);
  }
  const auto measurement_at = [&](const cv::Point2f& p) {
    const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
    return u < 0 || v < 0 || u >= w || v >= depth.height ? -1 : measurement_of_pixel[v * w + u];
  };
  std::vector<cv::Vec6f> triangles;
  subdiv.getTriangleList(triangles);
  for (const cv::Vec6f& t : triangles) {
    const cv::Point2f a(t[0], t[1]), b(t[2], t[3]), c(t[4], t[5]);
    const int ids[3] = {measurement_at(a), measurement_at(b), measurement_at(c)};
    if (ids[0] < 0 || ids[1] < 0 || ids[2] < 0) continue;
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-9) continue;
    const int u0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int u1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int v0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int v1 =
        std::min(depth.height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        // Barycentric coordinates of the pixel in the triangle.
        const double l1 = ((b.y - c.y) * (u - c.x) + (c.x - b.x) * (v - c.y)) / area;
        const double l2 = ((c.y - a.y) * (u - c.x) + (a.x - c.x) * (v - c.y)) / area;
        const double l3 = 1.0 - l1 - l2;
        if (l1 < -1e-9 || l2 < -1e-9 || l3 < -1e-9) continue;
        out.at(u, v) = static_cast<float>(l1 * depth.depth_m[ids[0]] + l2 * depth.depth_m[ids[1]] +
                                          l3 * depth.depth_m[ids[2]]);
      }
    }
  }
  return out;
}

Image<float> JointBilateralUpsample(const ImageRgb8& rgb, const SparseDepth& depth,
                                    const FilterOptions& options) {
  CheckGuide(rgb, depth);
  ThrowIfInvalid(options.Validate());
  cv::Mat values(depth.height, depth.width, CV_32F, cv::Scalar(0));
  cv::Mat mask(depth.height, depth.width, CV_32F, cv::Scalar(0));
  for (size_t m = 0; m < depth.pixels.size(); ++m) {
    const int p = depth.pixels[m];
    values.at<float>(p / depth.width, p % depth.width) = depth.depth_m[m];
    mask.at<float>(p / depth.width, p % depth.width) = 1.0f;
  }
  cv::Mat guide;
  cv_bridge::AsMat(rgb).convertTo(guide, CV_32FC3);
  cv::Mat filtered_values, filtered_mask;
  const int d = 2 * options.radius_px + 1;
  cv::ximgproc::jointBilateralFilter(guide, values, filtered_values, d, options.sigma_colour,
                                     options.sigma_space_px);
  cv::ximgproc::jointBilateralFilter(guide, mask, filtered_mask, d, options.sigma_colour,
                                     options.sigma_space_px);
  Image<float> out = InterpolateNearest(depth);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float weight = filtered_mask.at<float>(v, u);
      if (weight > 1e-6f) out.at(u, v) = filtered_values.at<float>(v, u) / weight;
    }
  }
  return out;
}

Image<float> GuidedUpsample(const ImageRgb8& rgb, const SparseDepth& depth,
                            const FilterOptions& options) {
  CheckGuide(rgb, depth);
  ThrowIfInvalid(options.Validate());
  Image<float> nearest = InterpolateNearest(depth);
  cv::Mat guide;
  cv_bridge::AsMat(rgb).convertTo(guide, CV_32FC3, 1.0 / 255.0);
  cv::Mat filtered;
  cv::ximgproc::guidedFilter(guide, cv_bridge::AsMat(nearest), filtered, options.guided_radius_px,
                             options.guided_eps);
  Image<float> out(depth.width, depth.height, 1);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) out.at(u, v) = filtered.at<float>(v, u);
  }
  return out;
}

}  // namespace semloc::depth
