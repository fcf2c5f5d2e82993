#pragma once

// Drawing primitives shared by the station's and the office's procedural textures (OpenCV BGR
// images; colours are written as RGB).

#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

namespace semloc::scenes::generator::paint {

inline constexpr double kPi = std::numbers::pi;

// OpenCV stores BGR; every colour is written as RGB for readability.
inline cv::Scalar Rgb(int r, int g, int b) { return cv::Scalar(b, g, r); }

cv::Mat Canvas(int width, int height, const cv::Scalar& colour);
int UniformInt(std::mt19937_64& rng, int lo, int hi);  // inclusive.
// Adds independent per-pixel noise in [-amplitude, amplitude] to every channel equally.
void Grain(cv::Mat& image, std::mt19937_64& rng, double amplitude);
// Smooth noise in [0, 1] that tiles seamlessly: random values on a cells x cells lattice,
// wrapped and cubically interpolated.
cv::Mat ValueNoise(int width, int height, int cells, std::mt19937_64& rng);
// Multiplies the image by (1 + strength * (noise - 0.5)).
void Modulate(cv::Mat& image, const cv::Mat& noise, double strength);
void VerticalGradient(cv::Mat& image, const cv::Rect& rect, const cv::Scalar& top,
                      const cv::Scalar& bottom);
// Text centred on `centre`, scaled down if it would be wider than max_width.
void CentredText(cv::Mat& image, const std::string& text, cv::Point centre, double scale,
                 const cv::Scalar& colour, int thickness, int max_width = 0,
                 int font = cv::FONT_HERSHEY_DUPLEX);
// A clock hand from `back` behind the centre to `length` in front, at angle_from_12 radians.
void Hand(cv::Mat& image, cv::Point centre, double angle_from_12, double back, double length,
          int width, const cv::Scalar& colour);
cv::Point Polar(cv::Point centre, double radius, double angle_from_12);
// Wood grain; `planks` adds the joints of four planks per tile (benches, panelling).
cv::Mat Wood(std::mt19937_64& rng, const cv::Scalar& base, bool planks = true);

}  // namespace semloc::scenes::generator::paint
