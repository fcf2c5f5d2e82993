#include "multimodal/training_windows.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/validation.h"
#include "multimodal/evaluation.h"

namespace semloc::multimodal {
namespace {

// `box` (the window) plus `context` window pixels on every side, cut and scaled to the window's
// width x height plus the context.
ImageRgb8 CutAndScale(const CameraImage& image, const PixelBox& box, int width, int height,
                      int context) {
  const double su = (box.u1 - box.u0 + 1.0) / width, sv = (box.v1 - box.v0 + 1.0) / height;
  const int mu = static_cast<int>(std::lround(context * su));
  const int mv = static_cast<int>(std::lround(context * sv));
  const cv::Rect rect(box.u0 - mu, box.v0 - mv, box.u1 - box.u0 + 1 + 2 * mu,
                      box.v1 - box.v0 + 1 + 2 * mv);
  ImageRgb8 out(width + 2 * context, height + 2 * context, 3);
  cv::Mat dst = cv_bridge::AsMat(out);
  // Parts outside the image repeat its border rather than stretching what is inside.
  const cv::Mat source = cv_bridge::AsMat(image.rgb);
  const cv::Rect inside = rect & cv::Rect(0, 0, source.cols, source.rows);
  if (inside.area() == 0) return out;
  cv::Mat crop;
  cv::copyMakeBorder(source(inside), crop, inside.y - rect.y, rect.br().y - inside.br().y,
                     inside.x - rect.x, rect.br().x - inside.br().x, cv::BORDER_REPLICATE);
  cv::resize(crop, dst, dst.size(), 0, 0, cv::INTER_AREA);
  return out;
}

// `box` grown along one axis to `aspect` (width / height) about its centre.
PixelBox WithAspect(const PixelBox& box, double aspect) {
  const double w = box.u1 - box.u0 + 1, h = box.v1 - box.v0 + 1;
  const double cu = 0.5 * (box.u0 + box.u1 + 1), cv = 0.5 * (box.v0 + box.v1 + 1);
  const double nw = std::max(w, h * aspect), nh = std::max(h, w / aspect);
  return {static_cast<int>(std::lround(cu - 0.5 * nw)),
          static_cast<int>(std::lround(cv - 0.5 * nh)),
          static_cast<int>(std::lround(cu + 0.5 * nw)) - 1,
          static_cast<int>(std::lround(cv + 0.5 * nh)) - 1};
}

std::vector<PixelBox> BoxesOf(const CameraAnnotations& annotations, const std::string& name) {
  std::vector<PixelBox> boxes;
  for (const CameraLandmarkAnnotation& l : annotations.landmarks) {
    if (l.class_name == name && l.visible_pixels > 0) {
      boxes.push_back({l.box[0], l.box[1], l.box[2], l.box[3]});
    }
  }
  return boxes;
}

}  // namespace

std::string WindowCutOptions::Validate() const {
  std::string v;
  const std::string p = "WindowCutOptions";
  RequireFinite(v, window_px >= 8, p, "window_px", window_px, ">= 8 (pixels)");
  RequireFinite(v, min_visible_fraction >= 0.0 && min_visible_fraction <= 1.0, p,
                "min_visible_fraction", min_visible_fraction, "in [0, 1]");
  RequireFinite(v, min_box_px >= 1, p, "min_box_px", min_box_px, ">= 1 (pixels)");
  RequireFinite(v, context_px >= 0, p, "context_px", context_px, ">= 0 (pixels)");
  RequireFinite(v, max_negative_overlap >= 0.0 && max_negative_overlap < 1.0, p,
                "max_negative_overlap", max_negative_overlap, "in [0, 1)");
  return v;
}

void WindowSize(double aspect, int window_px, int& width, int& height) {
  if (aspect >= 1.0) {
    height = window_px;
    width = static_cast<int>(std::lround(window_px * aspect));
  } else {
    width = window_px;
    height = static_cast<int>(std::lround(window_px / aspect));
  }
}

std::vector<PixelBox> PositiveBoxes(const CameraAnnotations& annotations,
                                    const std::string& class_name,
                                    const WindowCutOptions& options) {
  std::vector<PixelBox> boxes;
  for (const CameraLandmarkAnnotation& l : annotations.landmarks) {
    if (l.class_name != class_name || l.visible_fraction < options.min_visible_fraction) continue;
    const PixelBox box{l.box[0], l.box[1], l.box[2], l.box[3]};
    if (std::min(box.u1 - box.u0 + 1, box.v1 - box.v0 + 1) < options.min_box_px) continue;
    boxes.push_back(box);
  }
  return boxes;
}

std::vector<ImageRgb8> CutPositives(const CameraImage& image, const CameraAnnotations& annotations,
                                    const std::string& class_name, double aspect,
                                    const WindowCutOptions& options) {
  ThrowIfInvalid(options.Validate());
  int width = 0, height = 0;
  WindowSize(aspect, options.window_px, width, height);
  std::vector<ImageRgb8> positives;
  for (const PixelBox& box : PositiveBoxes(annotations, class_name, options)) {
    positives.push_back(
        CutAndScale(image, WithAspect(box, aspect), width, height, options.context_px));
  }
  return positives;
}

ImageRgb8 CutWindow(const CameraImage& image, const PixelBox& box, double aspect,
                    const WindowCutOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (box.u1 < box.u0 || box.v1 < box.v0 || !(aspect > 0.0)) {
    throw InputError("CutWindow: box [" + std::to_string(box.u0) + ", " + std::to_string(box.v0) +
                     ", " + std::to_string(box.u1) + ", " + std::to_string(box.v1) +
                     "] with aspect " + std::to_string(aspect) +
                     ": expected a non-empty box and an aspect > 0");
  }
  int width = 0, height = 0;
  WindowSize(aspect, options.window_px, width, height);
  return CutAndScale(image, WithAspect(box, aspect), width, height, options.context_px);
}

std::vector<ImageRgb8> CutNegatives(const CameraImage& image, const CameraAnnotations& annotations,
                                    const std::string& class_name, double aspect, int count,
                                    const WindowCutOptions& options, std::mt19937_64& rng) {
  ThrowIfInvalid(options.Validate());
  int width = 0, height = 0;
  WindowSize(aspect, options.window_px, width, height);
  const std::vector<PixelBox> objects = BoxesOf(annotations, class_name);
  const int image_w = image.rgb.width, image_h = image.rgb.height;
  // Box sizes by their smaller side; the larger follows the aspect and must fit the image.
  const int max_side =
      std::max(options.min_box_px,
               static_cast<int>(
                   std::min(image_w / std::max(aspect, 1.0), image_h * std::min(aspect, 1.0)) / 2));
  std::vector<ImageRgb8> negatives;
  for (int n = 0; n < count; ++n) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const int side = std::uniform_int_distribution<int>(options.min_box_px, max_side)(rng);
      const int bw = aspect >= 1.0 ? static_cast<int>(std::lround(side * aspect)) : side;
      const int bh = aspect >= 1.0 ? side : static_cast<int>(std::lround(side / aspect));
      if (bw > image_w || bh > image_h) continue;
      const int u = std::uniform_int_distribution<int>(0, image_w - bw)(rng);
      const int v = std::uniform_int_distribution<int>(0, image_h - bh)(rng);
      const PixelBox box{u, v, u + bw - 1, v + bh - 1};
      const bool overlaps = std::any_of(objects.begin(), objects.end(), [&](const PixelBox& o) {
        return Overlap(o, box) > options.max_negative_overlap;
      });
      if (overlaps) continue;
      negatives.push_back(CutAndScale(image, box, width, height, options.context_px));
      break;
    }
  }
  return negatives;
}

}  // namespace semloc::multimodal
