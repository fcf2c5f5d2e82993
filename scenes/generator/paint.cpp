#include "scenes/generator/paint.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scenes/generator/textures.h"

namespace semloc::scenes::generator::paint {

cv::Mat Canvas(int width, int height, const cv::Scalar& colour) {
  return cv::Mat(height, width, CV_8UC3, colour);
}

int UniformInt(std::mt19937_64& rng, int lo, int hi) {  // inclusive.
  return lo + static_cast<int>(Uniform01(rng) * (hi - lo + 1));
}

// Adds independent per-pixel noise in [-amplitude, amplitude] to every channel equally.
void Grain(cv::Mat& image, std::mt19937_64& rng, double amplitude) {
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double d = (Uniform01(rng) * 2.0 - 1.0) * amplitude;
      for (int c = 0; c < 3; ++c) row[x][c] = cv::saturate_cast<uchar>(row[x][c] + d);
    }
  }
}

// Smooth noise in [0, 1] that tiles seamlessly: random values on a cells x cells lattice,
// wrapped and cubically interpolated.
cv::Mat ValueNoise(int width, int height, int cells, std::mt19937_64& rng) {
  cv::Mat lattice(cells, cells, CV_32F);
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) lattice.at<float>(y, x) = static_cast<float>(Uniform01(rng));
  }
  cv::Mat padded;
  cv::copyMakeBorder(lattice, padded, 2, 2, 2, 2, cv::BORDER_WRAP);
  const double sx = static_cast<double>(width) / cells, sy = static_cast<double>(height) / cells;
  cv::Mat big;
  cv::resize(padded, big, cv::Size(), sx, sy, cv::INTER_CUBIC);
  cv::Mat out =
      big(cv::Rect(static_cast<int>(2 * sx), static_cast<int>(2 * sy), width, height)).clone();
  cv::normalize(out, out, 0.0, 1.0, cv::NORM_MINMAX);
  return out;
}

// Multiplies the image by (1 + strength * (noise - 0.5)).
void Modulate(cv::Mat& image, const cv::Mat& noise, double strength) {
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    const float* n = noise.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double f = 1.0 + strength * (n[x] - 0.5);
      for (int c = 0; c < 3; ++c) row[x][c] = cv::saturate_cast<uchar>(row[x][c] * f);
    }
  }
}

void VerticalGradient(cv::Mat& image, const cv::Rect& rect, const cv::Scalar& top,
                      const cv::Scalar& bottom) {
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const double t = rect.height > 1 ? static_cast<double>(y - rect.y) / (rect.height - 1) : 0.0;
    cv::line(image, {rect.x, y}, {rect.x + rect.width - 1, y}, top * (1.0 - t) + bottom * t);
  }
}

// Text centred on `centre`, scaled down if it would be wider than max_width.
void CentredText(cv::Mat& image, const std::string& text, cv::Point centre, double scale,
                 const cv::Scalar& colour, int thickness, int max_width, int font) {
  int baseline = 0;
  cv::Size size = cv::getTextSize(text, font, scale, thickness, &baseline);
  if (max_width > 0 && size.width > max_width) {
    scale *= static_cast<double>(max_width) / size.width;
    size = cv::getTextSize(text, font, scale, thickness, &baseline);
  }
  cv::putText(image, text, {centre.x - size.width / 2, centre.y + size.height / 2}, font, scale,
              colour, thickness, cv::LINE_AA);
}

void Hand(cv::Mat& image, cv::Point centre, double angle_from_12, double back, double length,
          int width, const cv::Scalar& colour) {
  const double s = std::sin(angle_from_12), c = std::cos(angle_from_12);
  const cv::Point tip(centre.x + static_cast<int>(std::lround(length * s)),
                      centre.y - static_cast<int>(std::lround(length * c)));
  const cv::Point tail(centre.x - static_cast<int>(std::lround(back * s)),
                       centre.y + static_cast<int>(std::lround(back * c)));
  cv::line(image, tail, tip, colour, width, cv::LINE_AA);
}

cv::Point Polar(cv::Point centre, double radius, double angle_from_12) {
  return {centre.x + static_cast<int>(std::lround(radius * std::sin(angle_from_12))),
          centre.y - static_cast<int>(std::lround(radius * std::cos(angle_from_12)))};
}

cv::Mat Wood(std::mt19937_64& rng, const cv::Scalar& base, bool planks) {
  const int n = 256;
  cv::Mat img = Canvas(n, n, base);
  Modulate(img, ValueNoise(n, n, 4, rng), 0.2);
  for (int y = 0; y < n; y += 3) {
    const double d = (Uniform01(rng) - 0.5) * 24;
    cv::line(img, {0, y}, {n, y + UniformInt(rng, -2, 2)}, base * (1.0 + d / 255.0), 1);
  }
  if (planks) {
    for (int y = 0; y <= n; y += n / 4) cv::line(img, {0, y}, {n, y}, base * 0.5, 3);
  }
  return img;
}

}  // namespace semloc::scenes::generator::paint
