#include "harness/internal/sr_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/angles.h"

namespace semloc::harness::internal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Median(std::vector<double>& values) {
  if (values.empty()) return kNaN;
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// 255 where the true depth jumps to a 4-neighbour by more than the edge threshold.
cv::Mat DepthEdges(const ImageF32& depth, const MaskOptions& options) {
  cv::Mat edges = cv::Mat::zeros(depth.height, depth.width, CV_8U);
  const auto jump = [&](float a, float b) {
    if (std::isfinite(a) != std::isfinite(b)) return true;
    if (!std::isfinite(a)) return false;
    return std::abs(a - b) > options.edge_jump_m + options.edge_jump_fraction * std::min(a, b);
  };
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float d = depth.at(u, v);
      if (u + 1 < depth.width && jump(d, depth.at(u + 1, v))) {
        edges.at<std::uint8_t>(v, u) = edges.at<std::uint8_t>(v, u + 1) = 255;
      }
      if (v + 1 < depth.height && jump(d, depth.at(u, v + 1))) {
        edges.at<std::uint8_t>(v, u) = edges.at<std::uint8_t>(v + 1, u) = 255;
      }
    }
  }
  return edges;
}

// Whether every true point within `radius` pixels of (u, v) lies within `tolerance` of the plane
// through (u, v)'s point with its normal.
bool OnPlane(const SceneRepresentation& truth, int u, int v, int radius, double tolerance) {
  const float* p = &truth.points_m.data[(static_cast<size_t>(v) * truth.points_m.width + u) * 3];
  const float* n = &truth.normals.data[(static_cast<size_t>(v) * truth.normals.width + u) * 3];
  if (!std::isfinite(n[0])) return false;
  for (int dv = -radius; dv <= radius; ++dv) {
    for (int du = -radius; du <= radius; ++du) {
      const int nu = u + du, nv = v + dv;
      if (nu < 0 || nv < 0 || nu >= truth.points_m.width || nv >= truth.points_m.height) {
        return false;
      }
      const float* q =
          &truth.points_m.data[(static_cast<size_t>(nv) * truth.points_m.width + nu) * 3];
      if (!std::isfinite(q[0])) return false;
      const double distance = (q[0] - p[0]) * n[0] + (q[1] - p[1]) * n[1] + (q[2] - p[2]) * n[2];
      if (std::abs(distance) > tolerance) return false;
    }
  }
  return true;
}

}  // namespace

double ErrorSums::Rmse() const { return count == 0 ? kNaN : std::sqrt(sum_squared / count); }
double ErrorSums::Mae() const { return count == 0 ? kNaN : sum_absolute / count; }

ScoringMasks MakeScoringMasks(const ImageF32& truth_depth_m, const SceneRepresentation& truth,
                              const depth::SparseDepth& input, const MaskOptions& options) {
  const int width = truth_depth_m.width, height = truth_depth_m.height;
  ScoringMasks masks;
  masks.scored = cv::Mat::zeros(height, width, CV_8U);
  std::vector<cv::Point> points;
  for (int pixel : input.pixels) points.emplace_back(pixel % width, pixel / width);
  if (points.size() >= 3) {
    std::vector<cv::Point> hull;
    cv::convexHull(points, hull);
    cv::fillConvexPoly(masks.scored, hull, cv::Scalar(255));
  }
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (!std::isfinite(truth_depth_m.at(u, v))) masks.scored.at<std::uint8_t>(v, u) = 0;
    }
  }
  cv::Mat near_edges;
  const int size = 2 * options.edge_radius_px + 1;
  cv::dilate(DepthEdges(truth_depth_m, options), near_edges,
             cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size)));
  cv::bitwise_and(near_edges, masks.scored, masks.edge);
  masks.planar = cv::Mat::zeros(height, width, CV_8U);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      if (masks.scored.at<std::uint8_t>(v, u) == 0 || near_edges.at<std::uint8_t>(v, u) != 0) {
        continue;
      }
      if (OnPlane(truth, u, v, options.normal_radius_px, options.planar_tolerance_m)) {
        masks.planar.at<std::uint8_t>(v, u) = 255;
      }
    }
  }
  return masks;
}

ErrorSums DepthErrors(const ImageF32& estimate, const ImageF32& truth, const cv::Mat& mask) {
  ErrorSums sums;
  for (int v = 0; v < truth.height; ++v) {
    const std::uint8_t* in = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < truth.width; ++u) {
      if (in[u] == 0) continue;
      const float e = estimate.at(u, v);
      sums.Add(std::isfinite(e) ? e - truth.at(u, v) : truth.at(u, v));
    }
  }
  return sums;
}

ErrorSums HeldOutErrors(const ImageF32& estimate, const depth::SparseDepth& held_out) {
  ErrorSums sums;
  for (size_t i = 0; i < held_out.pixels.size(); ++i) {
    const float e = estimate.data[static_cast<size_t>(held_out.pixels[i])];
    sums.Add(std::isfinite(e) ? e - held_out.depth_m[i] : held_out.depth_m[i]);
  }
  return sums;
}

NormalErrors CompareNormals(const ImageF32& normals, const ImageF32& truth, const cv::Mat& scored,
                            const cv::Mat& planar) {
  std::vector<double> all, on_planes;
  long under_10 = 0;
  for (int v = 0; v < truth.height; ++v) {
    for (int u = 0; u < truth.width; ++u) {
      if (scored.at<std::uint8_t>(v, u) == 0 || !std::isfinite(truth.at(u, v, 0))) continue;
      double angle = 90.0;
      if (std::isfinite(normals.at(u, v, 0))) {
        double dot = 0.0;
        for (int c = 0; c < 3; ++c) dot += double(normals.at(u, v, c)) * truth.at(u, v, c);
        angle = RadToDeg(std::acos(std::clamp(dot, -1.0, 1.0)));
      }
      all.push_back(angle);
      if (angle < 10.0) ++under_10;
      if (planar.at<std::uint8_t>(v, u) != 0) on_planes.push_back(angle);
    }
  }
  NormalErrors errors;
  errors.under_10_pct = all.empty() ? kNaN : 100.0 * under_10 / all.size();
  errors.median_deg = Median(all);
  errors.planar_median_deg = Median(on_planes);
  return errors;
}

}  // namespace semloc::harness::internal
