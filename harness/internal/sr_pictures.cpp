#include "harness/internal/sr_pictures.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/opencv_bridge.h"

namespace semloc::harness::internal {
namespace {

void Write(const std::filesystem::path& path, const cv::Mat& bgr) {
  if (!cv::imwrite(path.string(), bgr)) {
    throw std::runtime_error("cannot write " + path.string());
  }
}

// Depth in [near, far] through the TURBO map (near red), black where not finite.
cv::Mat ColourDepth(const ImageF32& depth, double near, double far) {
  cv::Mat scaled(depth.height, depth.width, CV_8U);
  cv::Mat invalid = cv::Mat::zeros(depth.height, depth.width, CV_8U);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float d = depth.at(u, v);
      if (!std::isfinite(d)) {
        invalid.at<std::uint8_t>(v, u) = 255;
        scaled.at<std::uint8_t>(v, u) = 0;
        continue;
      }
      const double t = std::clamp((far - d) / std::max(1e-6, far - near), 0.0, 1.0);
      scaled.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(std::lround(255 * t));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), invalid);
  return colour;
}

void DrawPoints(cv::Mat& bgr, const depth::SparseDepth& points, const cv::Scalar& colour) {
  for (int pixel : points.pixels) {
    bgr.at<cv::Vec3b>(pixel / points.width, pixel % points.width) =
        cv::Vec3b(colour[0], colour[1], colour[2]);
  }
}

}  // namespace

void WriteSrPictures(const std::filesystem::path& prefix, const SrPictureInputs& in) {
  const std::string base = prefix.string();
  cv::Mat bgr;
  cv::cvtColor(cv_bridge::AsMat(*in.rgb), bgr, cv::COLOR_RGB2BGR);
  DrawPoints(bgr, *in.input, cv::Scalar(0, 255, 0));
  DrawPoints(bgr, *in.held_out, cv::Scalar(0, 0, 255));
  Write(base + "_image.png", bgr);

  std::vector<float> depths;
  for (int v = 0; v < in.truth->height; ++v) {
    for (int u = 0; u < in.truth->width; ++u) {
      if (in.scored->at<std::uint8_t>(v, u) != 0) depths.push_back(in.truth->at(u, v));
    }
  }
  double near = 0.5, far = 10.0;
  if (!depths.empty()) {
    std::sort(depths.begin(), depths.end());
    near = depths[depths.size() / 100];
    far = depths[depths.size() - 1 - depths.size() / 100];
  }
  Write(base + "_truth.png", ColourDepth(*in.truth, near, far));
  Write(base + "_initial.png", ColourDepth(*in.initial, near, far));
  Write(base + "_mrf.png", ColourDepth(*in.mrf, near, far));

  cv::Mat error = cv::Mat::zeros(in.truth->height, in.truth->width, CV_8U);
  for (int v = 0; v < in.truth->height; ++v) {
    for (int u = 0; u < in.truth->width; ++u) {
      if (in.scored->at<std::uint8_t>(v, u) == 0) continue;
      const double e = std::abs(double(in.mrf->at(u, v)) - in.truth->at(u, v));
      error.at<std::uint8_t>(v, u) =
          static_cast<std::uint8_t>(std::lround(255 * std::min(1.0, e / 0.10)));
    }
  }
  cv::Mat error_colour;
  cv::applyColorMap(error, error_colour, cv::COLORMAP_INFERNO);
  error_colour.setTo(cv::Scalar(0, 0, 0), *in.scored == 0);
  Write(base + "_error.png", error_colour);

  cv::Mat normals = cv::Mat::zeros(in.truth->height, in.truth->width, CV_8UC3);
  for (int v = 0; v < in.truth->height; ++v) {
    for (int u = 0; u < in.truth->width; ++u) {
      if (!std::isfinite(in.mrf_normals->at(u, v, 0))) continue;
      cv::Vec3b& p = normals.at<cv::Vec3b>(v, u);
      for (int c = 0; c < 3; ++c) {
        // BGR order: blue = z, green = y, red = x.
        p[2 - c] = static_cast<std::uint8_t>(
            std::lround(127.5 * (1.0 + std::clamp<double>(in.mrf_normals->at(u, v, c), -1, 1))));
      }
    }
  }
  Write(base + "_normals.png", normals);
}

}  // namespace semloc::harness::internal
