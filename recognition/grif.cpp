#include "recognition/grif.h"

// Hand-written: OpenCV has no G-RIF. The scale space, Harris responses, colour conversion and
// blurs are OpenCV's; what is written here is the part selection, the steerable orientation and
// the 21-region descriptor that seed 001 sec. 4.2 describes.

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/angles.h"
#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/validation.h"
#include "recognition/internal/extractor_input.h"

namespace semloc::recognition {
namespace {

constexpr int kOrientationBins = 36;
constexpr int kBorderPx = 2;

// One octave of the scale space; octave pixel x has its centre at input coordinate a * x + b.
struct Octave {
  std::vector<cv::Mat> gauss;  // intervals + 3 levels, CV_32F grey in [0, 1].
  std::vector<cv::Mat> dog;    // intervals + 2 levels.
  double a = 1.0;
  double b = 0.5;
};

// The octaves, and the input's colour once: descriptors read hue and saturation at the input
// pixel under each support point. Colour planes per octave (and of the doubled image) would
// multiply the memory a panorama touches several times over for no gain in the 4 hue bins.
struct ScaleSpace {
  std::vector<Octave> octaves;
  cv::Mat hsv;  // CV_8UC3, OpenCV's HSV_FULL: hue 0-255 for 0-360 degrees, saturation 0-255.
};

// A part found in an octave, before description (octave pixels).
struct Candidate {
  int octave = 0;
  int level = 0;  // the Gaussian level it is described on.
  float x = 0.0f;
  float y = 0.0f;
  float sigma = 1.0f;
};

ScaleSpace BuildScaleSpace(const ImageRgb8& rgb, const GrifOptions& options) {
  ScaleSpace space;
  const cv::Mat input = cv_bridge::AsMat(rgb);
  cv::cvtColor(input, space.hsv, cv::COLOR_RGB2HSV_FULL);
  cv::Mat rgb_f;
  input.convertTo(rgb_f, CV_32FC3, 1.0 / 255.0);
  cv::Mat grey;
  cv::cvtColor(rgb_f, grey, cv::COLOR_RGB2GRAY);
  double a = 1.0;
  double b = 0.5;
  double assumed_sigma = 0.5;  // the camera's own blur (semloc's choice, as SIFT).
  if (options.upsample) {
    cv::resize(grey, grey, cv::Size(), 2.0, 2.0, cv::INTER_LINEAR);
    a = 0.5;
    b = 0.25;
    assumed_sigma = 1.0;
  }
  const double first = std::sqrt(
      std::max(0.01, options.base_sigma * options.base_sigma - assumed_sigma * assumed_sigma));
  cv::GaussianBlur(grey, grey, cv::Size(), first, first, cv::BORDER_REFLECT);

  std::vector<Octave>& octaves = space.octaves;
  const int levels = options.intervals + 3;
  const double k = std::pow(2.0, 1.0 / options.intervals);
  while (std::min(grey.cols, grey.rows) >= options.min_octave_side_px) {
    Octave octave;
    octave.a = a;
    octave.b = b;
    octave.gauss.push_back(grey);
    for (int i = 1; i < levels; ++i) {
      const double previous = options.base_sigma * std::pow(k, i - 1);
      const double step = previous * std::sqrt(k * k - 1.0);
      cv::Mat next;
      cv::GaussianBlur(octave.gauss.back(), next, cv::Size(), step, step, cv::BORDER_REFLECT);
      octave.gauss.push_back(next);
    }
    for (int i = 0; i + 1 < levels; ++i)
      octave.dog.push_back(octave.gauss[i + 1] - octave.gauss[i]);
    // The next octave starts from the level blurred twice the base: every second pixel.
    const cv::Mat& source = octave.gauss[options.intervals];
    cv::resize(source, grey, cv::Size(source.cols / 2, source.rows / 2), 0, 0, cv::INTER_NEAREST);
    octaves.push_back(std::move(octave));
    a *= 2.0;
  }
  return space;
}

// Vertex offset of a parabola through (-1, m), (0, c), (1, p), clamped to [-0.5, 0.5].
float ParabolaOffset(float m, float c, float p) {
  const float denominator = m - 2.0f * c + p;
  if (std::abs(denominator) < 1e-12f) return 0.0f;
  return std::clamp(0.5f * (m - p) / denominator, -0.5f, 0.5f);
}

bool IsScaleSpaceExtremum(const Octave& octave, int i, int x, int y) {
  const float v = octave.dog[i].at<float>(y, x);
  const bool maximum = v > 0.0f;
  for (int di = -1; di <= 1; ++di) {
    const cv::Mat& d = octave.dog[i + di];
    for (int dy = -1; dy <= 1; ++dy) {
      const float* row = d.ptr<float>(y + dy);
      for (int dx = -1; dx <= 1; ++dx) {
        if (di == 0 && dx == 0 && dy == 0) continue;
        const float w = row[x + dx];
        if (maximum ? w >= v : w <= v) return false;
      }
    }
  }
  return true;
}

// Blobs, not edges: the ratio of the DoG's principal curvatures stays below edge_ratio.
bool IsBlob(const cv::Mat& d, int x, int y, double edge_ratio) {
  const float c = d.at<float>(y, x);
  const float dxx = d.at<float>(y, x + 1) + d.at<float>(y, x - 1) - 2.0f * c;
  const float dyy = d.at<float>(y + 1, x) + d.at<float>(y - 1, x) - 2.0f * c;
  const float dxy = 0.25f * (d.at<float>(y + 1, x + 1) - d.at<float>(y + 1, x - 1) -
                             d.at<float>(y - 1, x + 1) + d.at<float>(y - 1, x - 1));
  const double det = dxx * dyy - dxy * dxy;
  const double trace = dxx + dyy;
  return det > 0.0 && trace * trace * edge_ratio < (edge_ratio + 1.0) * (edge_ratio + 1.0) * det;
}

void FindConvexParts(const Octave& octave, int o, const GrifOptions& options,
                     std::vector<Candidate>& out) {
  const int rows = octave.dog[0].rows;
  const int cols = octave.dog[0].cols;
  for (int i = 1; i <= options.intervals; ++i) {
    const cv::Mat& d = octave.dog[i];
    for (int y = kBorderPx; y < rows - kBorderPx; ++y) {
      const float* row = d.ptr<float>(y);
      for (int x = kBorderPx; x < cols - kBorderPx; ++x) {
        if (std::abs(row[x]) < options.contrast_threshold) continue;
        if (!IsScaleSpaceExtremum(octave, i, x, y)) continue;
        if (!IsBlob(d, x, y, options.edge_ratio)) continue;
        const float ds = ParabolaOffset(octave.dog[i - 1].at<float>(y, x), row[x],
                                        octave.dog[i + 1].at<float>(y, x));
        const float dx = ParabolaOffset(row[x - 1], row[x], row[x + 1]);
        const float dy = ParabolaOffset(d.at<float>(y - 1, x), row[x], d.at<float>(y + 1, x));
        const float sigma = static_cast<float>(
            options.base_sigma * std::pow(2.0, (i + ds) / static_cast<double>(options.intervals)));
        out.push_back({o, i, x + dx, y + dy, sigma});
      }
    }
  }
}

// Harris corners of the octave's first DoG level's Gaussian, sized at the DoG level where the
// response at the corner is largest (its characteristic scale).
void FindCornerParts(const Octave& octave, int o, const GrifOptions& options,
                     std::vector<Candidate>& out) {
  cv::Mat response;
  cv::cornerHarris(octave.gauss[1], response, 3, 3, options.harris_k, cv::BORDER_REFLECT);
  double max_response = 0.0;
  cv::minMaxLoc(response, nullptr, &max_response);
  if (max_response <= 0.0) return;
  cv::Mat dilated;
  cv::dilate(response, dilated, cv::Mat());
  const float threshold = static_cast<float>(options.harris_relative_threshold * max_response);
  for (int y = kBorderPx; y < response.rows - kBorderPx; ++y) {
    const float* r = response.ptr<float>(y);
    const float* m = dilated.ptr<float>(y);
    for (int x = kBorderPx; x < response.cols - kBorderPx; ++x) {
      if (r[x] < threshold || r[x] < m[x]) continue;
      int best = 1;
      for (int i = 2; i <= options.intervals; ++i) {
        if (std::abs(octave.dog[i].at<float>(y, x)) > std::abs(octave.dog[best].at<float>(y, x))) {
          best = i;
        }
      }
      const float sigma = static_cast<float>(
          options.base_sigma * std::pow(2.0, best / static_cast<double>(options.intervals)));
      out.push_back({o, best, static_cast<float>(x), static_cast<float>(y), sigma});
    }
  }
}

cv::Vec2f Gradient(const cv::Mat& image, int x, int y) {
  return {image.at<float>(y, x + 1) - image.at<float>(y, x - 1),
          image.at<float>(y + 1, x) - image.at<float>(y - 1, x)};
}

// The steered first-derivative response at angle t, summed with Gaussian weights, is largest
// where the gradients agree; a magnitude-weighted histogram of gradient angles finds that angle
// even on symmetric blobs, where a plain weighted sum of gradients cancels (semloc's choice).
float DominantOrientation(const cv::Mat& image, const Candidate& part) {
  std::array<double, kOrientationBins> histogram{};
  const double window = 1.5 * part.sigma;
  const int radius = static_cast<int>(std::ceil(3.0 * window));
  const int cx = static_cast<int>(std::lround(part.x));
  const int cy = static_cast<int>(std::lround(part.y));
  for (int dy = -radius; dy <= radius; ++dy) {
    const int y = cy + dy;
    if (y < 1 || y >= image.rows - 1) continue;
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = cx + dx;
      if (x < 1 || x >= image.cols - 1) continue;
      const cv::Vec2f g = Gradient(image, x, y);
      const double weight = std::exp(-(dx * dx + dy * dy) / (2.0 * window * window));
      const double angle = std::atan2(g[1], g[0]);
      int bin = static_cast<int>(std::floor((angle + kPi) / kTwoPi * kOrientationBins));
      bin = std::clamp(bin, 0, kOrientationBins - 1);
      histogram[bin] += weight * std::hypot(g[0], g[1]);
    }
  }
  std::array<double, kOrientationBins> smooth{};
  for (int i = 0; i < kOrientationBins; ++i) {
    smooth[i] = 0.25 * histogram[(i + kOrientationBins - 1) % kOrientationBins] +
                0.5 * histogram[i] + 0.25 * histogram[(i + 1) % kOrientationBins];
  }
  const int peak =
      static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  const float offset = ParabolaOffset(
      static_cast<float>(smooth[(peak + kOrientationBins - 1) % kOrientationBins]),
      static_cast<float>(smooth[peak]), static_cast<float>(smooth[(peak + 1) % kOrientationBins]));
  return static_cast<float>(WrapAngle(-kPi + (peak + 0.5 + offset) * kTwoPi / kOrientationBins));
}

// Adds `weight` to circular bins `bins` at fractional position `position` (bin centres at
// integers + 0.5), split linearly between the two nearest bins.
void AddCircular(float* histogram, int bins, double position, double weight) {
  const double shifted = position - 0.5;
  const double lower = std::floor(shifted);
  const double fraction = shifted - lower;
  const int i0 = ((static_cast<int>(lower) % bins) + bins) % bins;
  histogram[i0] += static_cast<float>(weight * (1.0 - fraction));
  histogram[(i0 + 1) % bins] += static_cast<float>(weight * fraction);
}

void NormalizeClamped(float* values, int n, float clamp) {
  double norm = 0.0;
  for (int i = 0; i < n; ++i) norm += values[i] * values[i];
  if (norm <= 0.0) return;
  float scale = static_cast<float>(1.0 / std::sqrt(norm));
  for (int i = 0; i < n; ++i) values[i] = std::min(values[i] * scale, clamp);
  norm = 0.0;
  for (int i = 0; i < n; ++i) norm += values[i] * values[i];
  scale = static_cast<float>(1.0 / std::sqrt(norm));
  for (int i = 0; i < n; ++i) values[i] *= scale;
}

// Region of a support point at normalized radius r (< 1) and angle a (radians, in the part's
// frame): 0 the centre disc, 1-8 the inner ring's sectors, 9-20 the outer ring's; the sector
// is returned as a fractional position for AddCircular.
struct RegionSlot {
  int first = 0;  // first region of the ring.
  int count = 1;  // sectors of the ring.
  double position = 0.5;
};
RegionSlot RegionOf(double r, double a) {
  if (r < 0.25) return {0, 1, 0.5};
  const double turn = (a + kPi) / kTwoPi;
  if (r < 0.5) return {1, 8, turn * 8.0};
  return {9, 12, turn * 12.0};
}

void Describe(const Octave& octave, const cv::Mat& hsv, const Candidate& part, float orientation,
              const GrifOptions& options, float* out) {
  constexpr int kEdge = 5;
  constexpr int kHue = 4;
  std::array<float, GrifExtractor::kRegions * kEdge> edge{};
  std::array<float, GrifExtractor::kRegions * kHue> hue{};
  const cv::Mat& image = octave.gauss[part.level];
  const double support = options.support_radius * part.sigma;
  const int radius = static_cast<int>(std::ceil(support));
  const double c = std::cos(orientation);
  const double s = std::sin(orientation);
  const int cx = static_cast<int>(std::lround(part.x));
  const int cy = static_cast<int>(std::lround(part.y));
  for (int dy = -radius; dy <= radius; ++dy) {
    const int y = cy + dy;
    if (y < 1 || y >= image.rows - 1) continue;
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = cx + dx;
      if (x < 1 || x >= image.cols - 1) continue;
      const double px = x - part.x;
      const double py = y - part.y;
      const double rx = c * px + s * py;  // rotated by -orientation: the part's frame.
      const double ry = -s * px + c * py;
      const double r = std::hypot(rx, ry) / support;
      if (r >= 1.0) continue;
      const double weight = std::exp(-r * r / (2.0 * 0.5 * 0.5));
      const RegionSlot slot = RegionOf(r, std::atan2(ry, rx));
      const cv::Vec2f g = Gradient(image, x, y);
      const double magnitude = std::hypot(g[0], g[1]);
      // Edge orientation relative to the part, modulo pi, in 4 bins.
      double relative = std::atan2(g[1], g[0]) - orientation;
      relative = std::fmod(std::fmod(relative, kPi) + kPi, kPi);
      const int u = std::clamp(static_cast<int>(octave.a * x + octave.b), 0, hsv.cols - 1);
      const int v = std::clamp(static_cast<int>(octave.a * y + octave.b), 0, hsv.rows - 1);
      const cv::Vec3b colour = hsv.at<cv::Vec3b>(v, u);
      const double saturation = colour[1] / 255.0;
      const double hue_position = colour[0] / 64.0;  // 4 bins over 256 hue steps.
      // A sector position splits between two neighbouring sectors of the ring.
      const double sp = slot.position - 0.5;
      const double lower = std::floor(sp);
      const double fraction = slot.count == 1 ? 0.0 : sp - lower;
      for (int side = 0; side < 2; ++side) {
        const double share = side == 0 ? 1.0 - fraction : fraction;
        if (share <= 0.0) continue;
        const int sector =
            ((static_cast<int>(lower) + side) % slot.count + slot.count) % slot.count;
        const int region = slot.first + (slot.count == 1 ? 0 : sector);
        float* e = edge.data() + region * kEdge;
        AddCircular(e, 4, relative / (kPi / 4.0), weight * share * magnitude);
        e[4] += static_cast<float>(weight * share * magnitude);
        if (saturation >= options.min_saturation) {
          AddCircular(hue.data() + region * kHue, 4, hue_position, weight * share * saturation);
        }
      }
    }
  }
  NormalizeClamped(edge.data(), static_cast<int>(edge.size()), 0.2f);
  NormalizeClamped(hue.data(), static_cast<int>(hue.size()), 1.0f);
  double norm = 0.0;
  for (int region = 0; region < GrifExtractor::kRegions; ++region) {
    float* d = out + region * GrifExtractor::kBinsPerRegion;
    for (int i = 0; i < kEdge; ++i) d[i] = edge[region * kEdge + i];
    for (int i = 0; i < kHue; ++i) {
      d[kEdge + i] = static_cast<float>(options.hue_weight) * hue[region * kHue + i];
    }
    for (int i = 0; i < GrifExtractor::kBinsPerRegion; ++i) norm += d[i] * d[i];
  }
  const float scale = norm > 0.0 ? static_cast<float>(1.0 / std::sqrt(norm)) : 0.0f;
  for (int i = 0; i < GrifExtractor::kRegions * GrifExtractor::kBinsPerRegion; ++i) out[i] *= scale;
}

}  // namespace

std::string GrifOptions::Validate() const {
  std::string v;
  const std::string p = "GrifOptions";
  RequireFinite(v, base_sigma > 0.0, p, "base_sigma", base_sigma, "> 0 (pixels)");
  RequireFinite(v, intervals >= 1 && intervals <= 8, p, "intervals", intervals, "in [1, 8]");
  RequireFinite(v, min_octave_side_px >= 8, p, "min_octave_side_px", min_octave_side_px, ">= 8");
  RequireFinite(v, contrast_threshold > 0.0, p, "contrast_threshold", contrast_threshold, "> 0");
  RequireFinite(v, edge_ratio > 1.0, p, "edge_ratio", edge_ratio, "> 1");
  RequireFinite(v, harris_k > 0.0 && harris_k < 0.25, p, "harris_k", harris_k, "in (0, 0.25)");
  RequireFinite(v, harris_relative_threshold > 0.0 && harris_relative_threshold <= 1.0, p,
                "harris_relative_threshold", harris_relative_threshold, "in (0, 1]");
  RequireFinite(v, support_radius > 0.0, p, "support_radius", support_radius, "> 0");
  RequireFinite(v, hue_weight >= 0.0, p, "hue_weight", hue_weight, ">= 0");
  RequireFinite(v, min_saturation >= 0.0 && min_saturation < 1.0, p, "min_saturation",
                min_saturation, "in [0, 1)");
  return v;
}

GrifExtractor::GrifExtractor(const GrifOptions& options) : options_(options) {
  ThrowIfInvalid(options_.Validate());
}

LocalFeatures GrifExtractor::Extract(const ImageRgb8& rgb, const Image<std::uint8_t>* mask) const {
  internal::CheckExtractorInput(rgb, mask);
  LocalFeatures features;
  features.dim = dim();
  if (std::min(rgb.width, rgb.height) < 8) return features;
  const ScaleSpace space = BuildScaleSpace(rgb, options_);
  const std::vector<Octave>& octaves = space.octaves;
  std::vector<Candidate> candidates;
  for (int o = 0; o < static_cast<int>(octaves.size()); ++o) {
    FindConvexParts(octaves[o], o, options_, candidates);
    if (options_.corner_parts) FindCornerParts(octaves[o], o, options_, candidates);
  }
  std::vector<float> descriptor(dim());
  for (const Candidate& part : candidates) {
    const Octave& octave = octaves[part.octave];
    const PartPose pose{static_cast<float>(octave.a * part.x + octave.b),
                        static_cast<float>(octave.a * part.y + octave.b),
                        static_cast<float>(octave.a * part.sigma), 0.0f};
    if (mask != nullptr && !internal::OnMask(*mask, pose.x, pose.y)) continue;
    const float orientation = DominantOrientation(octave.gauss[part.level], part);
    Describe(octave, space.hsv, part, orientation, options_, descriptor.data());
    features.poses.push_back({pose.x, pose.y, pose.size, orientation});
    features.descriptors.insert(features.descriptors.end(), descriptor.begin(), descriptor.end());
  }
  return features;
}

}  // namespace semloc::recognition
