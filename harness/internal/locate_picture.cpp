#include "harness/internal/locate_picture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/image_io.h"
#include "core/opencv_bridge.h"

namespace semloc::harness::internal {
namespace {

constexpr int kWidth = 1024;

const cv::Scalar kTruth(40, 170, 40);
const cv::Scalar kEstimate(220, 40, 40);
const cv::Scalar kLandmark(90, 90, 90);
const cv::Scalar kObject(250, 200, 0);

void DrawPose(cv::Mat& image, const cv::Point2d& at, double yaw_image, const cv::Scalar& colour) {
  const cv::Point2d tip = at + 18.0 * cv::Point2d(std::cos(yaw_image), std::sin(yaw_image));
  cv::circle(image, at, 5, colour, cv::FILLED, cv::LINE_AA);
  cv::arrowedLine(image, at, tip, colour, 2, cv::LINE_AA, 0, 0.35);
}

void DrawDottedLine(cv::Mat& image, const cv::Point2d& a, const cv::Point2d& b,
                    const cv::Scalar& colour) {
  const double length = cv::norm(b - a);
  for (double t = 0.0; t < length; t += 8.0) {
    const cv::Point2d from = a + (b - a) * (t / length);
    const cv::Point2d to = a + (b - a) * (std::min(length, t + 4.0) / length);
    cv::line(image, from, to, colour, 1, cv::LINE_AA);
  }
}

}  // namespace

void WriteLocatePicture(const std::filesystem::path& path, const Panorama& panorama,
                        const LocateSummary& summary, const ObjectMap& map,
                        const scenes::SceneDescription& scene) {
  const double scale = static_cast<double>(kWidth) / panorama.camera.width;
  const int pano_height = static_cast<int>(std::lround(panorama.camera.height * scale));
  const double span_x = scene.floor_max.x() - scene.floor_min.x();
  const double span_y = scene.floor_max.y() - scene.floor_min.y();
  const double metres_to_px = std::min((kWidth - 40.0) / span_x, 480.0 / span_y);
  const int plan_height = static_cast<int>(std::ceil(span_y * metres_to_px)) + 40;
  cv::Mat picture(pano_height + plan_height, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));

  cv::Mat top = picture(cv::Rect(0, 0, kWidth, pano_height));
  cv::resize(cv_bridge::AsMat(panorama.rgb), top, top.size(), 0, 0, cv::INTER_AREA);
  for (const LocatedObject& o : summary.objects) {
    const double x = panorama.camera.XOfBearing(o.bearing) * scale;
    cv::line(top, cv::Point2d(x, 0), cv::Point2d(x, pano_height - 1), kObject, 1, cv::LINE_AA);
    if (o.box[0] >= 0) {
      const int u0 = static_cast<int>(o.box[0] * scale), v0 = static_cast<int>(o.box[1] * scale);
      const int u1 = static_cast<int>(o.box[2] * scale), v1 = static_cast<int>(o.box[3] * scale);
      if (u1 >= u0) {
        cv::rectangle(top, cv::Point(u0, v0), cv::Point(u1, v1), kObject, 1, cv::LINE_AA);
      }
    }
    cv::putText(top, o.class_name, cv::Point2d(x + 3, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4, kObject,
                1, cv::LINE_AA);
  }

  // Floor plan: x right, y up.
  const auto to_px = [&](double x, double y) {
    return cv::Point2d(20.0 + (x - scene.floor_min.x()) * metres_to_px,
                       pano_height + 20.0 + (scene.floor_max.y() - y) * metres_to_px);
  };
  cv::rectangle(picture, to_px(scene.floor_min.x(), scene.floor_max.y()),
                to_px(scene.floor_max.x(), scene.floor_min.y()), kLandmark, 1);
  for (const Landmark& l : map.landmarks) {
    cv::circle(picture, to_px(l.xyz_world.x(), l.xyz_world.y()), 3, kLandmark, cv::FILLED,
               cv::LINE_AA);
  }
  const cv::Point2d estimate = to_px(summary.estimate.x, summary.estimate.y);
  for (const LocatedObject& o : summary.objects) {
    for (const Landmark& l : map.landmarks) {
      if (l.instance_id == o.landmark) {
        DrawDottedLine(picture, estimate, to_px(l.xyz_world.x(), l.xyz_world.y()), kEstimate);
      }
    }
  }
  DrawPose(picture, to_px(summary.truth.x, summary.truth.y), -summary.truth.yaw, kTruth);
  DrawPose(picture, estimate, -summary.estimate.yaw, kEstimate);
  ImageRgb8 out(picture.cols, picture.rows, 3);
  cv::Mat view = cv_bridge::AsMat(out);
  picture.copyTo(view);
  WriteRgbPng(path, out);
}

}  // namespace semloc::harness::internal
