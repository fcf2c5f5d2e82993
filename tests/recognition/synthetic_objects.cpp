#include "tests/recognition/synthetic_objects.h"

#include <opencv2/imgproc.hpp>
#include <random>

#include "core/opencv_bridge.h"

namespace semloc::recognition::testing {

ImageRgb8 TexturedObject(int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> colour(0, 255);
  std::uniform_int_distribution<int> x(0, width - 1), y(0, height - 1);
  std::uniform_int_distribution<int> radius(3, std::max(4, std::min(width, height) / 6));
  ImageRgb8 image(width, height, 3, 128);
  cv::Mat mat = cv_bridge::AsMat(image);
  for (int i = 0; i < 60; ++i) {
    const cv::Scalar c(colour(rng), colour(rng), colour(rng));
    switch (i % 3) {
      case 0:
        cv::ellipse(mat, cv::Point(x(rng), y(rng)), cv::Size(radius(rng), radius(rng)), colour(rng),
                    0, 360, c, cv::FILLED, cv::LINE_AA);
        break;
      case 1:
        cv::rectangle(mat, cv::Rect(x(rng), y(rng), radius(rng), radius(rng)), c, cv::FILLED);
        break;
      default:
        cv::line(mat, cv::Point(x(rng), y(rng)), cv::Point(x(rng), y(rng)), c, 2, cv::LINE_AA);
    }
  }
  return image;
}

namespace {

ImageRgb8 WarpedBy(const ImageRgb8& image, const cv::Mat& affine) {
  ImageRgb8 out(image.width, image.height, 3, 128);
  cv::Mat target = cv_bridge::AsMat(out);
  cv::warpAffine(cv_bridge::AsMat(image), target, affine, target.size(), cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar(128, 128, 128));
  return out;
}

}  // namespace

ImageRgb8 Warped(const ImageRgb8& image, double scale, double angle_deg) {
  const cv::Point2f centre(image.width / 2.0f, image.height / 2.0f);
  return WarpedBy(image, cv::getRotationMatrix2D(centre, angle_deg, scale));
}

ImageRgb8 Sheared(const ImageRgb8& image, double shear) {
  cv::Mat affine =
      (cv::Mat_<double>(2, 3) << 1.0, shear, -shear * image.height / 2.0, 0.0, 1.0, 0.0);
  return WarpedBy(image, affine);
}

Image<std::uint8_t> FullMask(const ImageRgb8& image) {
  return Image<std::uint8_t>(image.width, image.height, 1, 255);
}

TrainingView ViewOf(const ImageRgb8& rgb, int class_id, int view_id) {
  return TrainingView{class_id, view_id, rgb, FullMask(rgb), rgb.width / 2.0f, rgb.height / 2.0f};
}

void Paste(ImageRgb8& panorama, const ImageRgb8& object, int centre_x) {
  const int top = panorama.height / 2 - object.height / 2;
  const int left = centre_x - object.width / 2;
  for (int v = 0; v < object.height; ++v) {
    for (int u = 0; u < object.width; ++u) {
      const int pu = ((left + u) % panorama.width + panorama.width) % panorama.width;
      for (int c = 0; c < 3; ++c) panorama.at(pu, top + v, c) = object.at(u, v, c);
    }
  }
}

ImageRgb8 PanoramaWith(int width, int height, const ImageRgb8& object, int centre_x,
                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> noise(110, 146);
  ImageRgb8 panorama(width, height, 3);
  for (auto& value : panorama.data) value = static_cast<std::uint8_t>(noise(rng));
  cv::Mat mat = cv_bridge::AsMat(panorama);
  cv::GaussianBlur(mat, mat, cv::Size(), 2.0);
  Paste(panorama, object, centre_x);
  return panorama;
}

}  // namespace semloc::recognition::testing
