#include "sim/degradation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"
#include "core/opencv_bridge.h"

namespace semloc::sim {
namespace {

constexpr int kChannels = 3;
// Harmonics summed into the lighting gain field: enough for an irregular pattern, few enough
// that it stays smooth and cheap.
constexpr int kLightingHarmonics = 8;

// Draws are made from the generator's raw 64-bit output (fully specified by the standard)
// rather than through std:: distributions (whose algorithms are left to the library), so the
// same seed gives the same image with any standard library.
double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), 53 random bits.
}

// Standard normal pairs by Marsaglia's polar method (no trigonometry: a third faster than
// Box-Muller, which matters at three draws per pixel).
class StandardNormal {
 public:
  double operator()(std::mt19937_64& rng) {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double x = 0.0, y = 0.0, r2 = 0.0;
    do {
      x = 2.0 * Uniform01(rng) - 1.0;
      y = 2.0 * Uniform01(rng) - 1.0;
      r2 = x * x + y * y;
    } while (r2 >= 1.0 || r2 == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(r2) / r2);
    spare_ = y * scale;
    has_spare_ = true;
    return x * scale;
  }

 private:
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// The shift of MotionBlurShiftPx from its parts: px_per_rad_s = width / (2 pi) * exposure,
// sin_relative = sin(bearing - motion_bearing), cos_elevation of the row.
double Shift(double px_per_rad_s, const CameraMotion& motion, double sin_relative,
             double cos_elevation, float range_m) {
  double bearing_rate = -motion.angular_speed;  // rad/s of a static point's bearing.
  const double rho = static_cast<double>(range_m) * cos_elevation;
  if (motion.linear_speed != 0.0 && std::isfinite(rho) && rho > 0.0) {
    bearing_rate += motion.linear_speed * sin_relative / rho;
  }
  return -px_per_rad_s * bearing_rate;
}

// 255 * (x / 255)^gamma by table lookup with linear interpolation (16 entries per level; error
// below 0.003 levels above one level), and std::pow below one level, where gamma < 1 is steep.
class ToneCurve {
 public:
  explicit ToneCurve(double gamma) : gamma_(gamma), table_(kSteps * 255 + 2) {
    for (std::size_t i = 0; i < table_.size(); ++i) table_[i] = Exact(double(i) / kSteps);
  }
  float operator()(float x) const {
    if (x < 1.0f) return static_cast<float>(Exact(std::max(x, 0.0f)));
    const float position = std::min(x, 255.0f) * kSteps;
    const int i = static_cast<int>(position);
    const float a = position - static_cast<float>(i);
    return table_[i] + a * (table_[i + 1] - table_[i]);
  }

 private:
  static constexpr int kSteps = 16;
  double Exact(double x) const { return 255.0 * std::pow(x / 255.0, gamma_); }
  double gamma_;
  std::vector<float> table_;
};

// Floating-point planar copy of an interleaved 8-bit RGB image: channel[c] holds colour c.
// Planes make the per-row prefix sums of the blur contiguous.
struct Planes {
  int width = 0;
  int height = 0;
  std::array<ImageF32, kChannels> channel;

  float* plane(int c) { return channel[c].data.data(); }
  float& at(int c, int u, int v) { return channel[c].at(u, v); }
};

Planes ToPlanes(const ImageRgb8& rgb) {
  Planes planes{rgb.width, rgb.height, {}};
  for (ImageF32& plane : planes.channel) plane = ImageF32(rgb.width, rgb.height, 1);
  for (int v = 0; v < rgb.height; ++v) {
    for (int u = 0; u < rgb.width; ++u) {
      for (int c = 0; c < kChannels; ++c) planes.at(c, u, v) = rgb.at(u, v, c);
    }
  }
  return planes;
}

// Step 2. Each pixel becomes the mean of its row over [x - L/2, x + L/2] (x its centre, L its
// signed shift), the row taken as piecewise constant and periodic (the seam wraps). Integrated
// exactly with per-row prefix sums, so the cost does not grow with the blur length and a
// one-pixel line spreads over exactly the columns its window touches.
void MotionBlur(const PanoramaCamera& camera, const CameraMotion& motion,
                const DegradationModel& model, const ImageF32& range, Planes& planes) {
  const int width = planes.width;
  const double px_per_rad_s = width / (2.0 * std::numbers::pi) * model.exposure_time_s;
  std::vector<double> sin_relative(width);
  for (int u = 0; u < width; ++u) {
    sin_relative[u] = std::sin(camera.BearingOfColumn(u) - motion.motion_bearing);
  }
  std::vector<double> shift(width);
  std::vector<double> prefix(width + 1);
  std::vector<float> row_out(width);
  for (int v = 0; v < planes.height; ++v) {
    const double cos_elevation = std::cos(camera.ElevationOfRow(v));
    for (int u = 0; u < width; ++u) {
      const float range_m = range.empty() ? std::numeric_limits<float>::infinity() : range.at(u, v);
      const double s = Shift(px_per_rad_s, motion, sin_relative[u], cos_elevation, range_m);
      shift[u] = std::clamp(s, -model.max_motion_blur_px, model.max_motion_blur_px);
    }
    for (int c = 0; c < kChannels; ++c) {
      float* row = planes.plane(c) + static_cast<std::size_t>(v) * width;
      prefix[0] = 0.0;
      for (int u = 0; u < width; ++u) prefix[u + 1] = prefix[u] + row[u];
      const double total = prefix[width];
      // Integral of the periodic row from 0 to x (any real x).
      const auto integral = [&](double x) {
        const double turns = std::floor(x / width);
        const double local = x - turns * width;  // [0, width]
        const int column = std::min(static_cast<int>(local), width - 1);
        return turns * total + prefix[column] + (local - column) * row[column];
      };
      for (int u = 0; u < width; ++u) {
        const double length = std::abs(shift[u]);
        if (length < 1e-9) {
          row_out[u] = row[u];
          continue;
        }
        const double centre = u + 0.5;
        row_out[u] = static_cast<float>(
            (integral(centre + 0.5 * length) - integral(centre - 0.5 * length)) / length);
      }
      std::copy(row_out.begin(), row_out.end(), row);
    }
  }
}

// Step 4: area average down to round(size / factor), bilinear back up (periodic in u,
// clamped in v), sampling the small image at the same continuous positions.
void LowerResolution(double factor, Planes& planes) {
  const int width = planes.width;
  const int height = planes.height;
  const int small_width = std::max(1, static_cast<int>(std::lround(width / factor)));
  const int small_height = std::max(1, static_cast<int>(std::lround(height / factor)));
  // Column and row lookups shared by all channels.
  std::vector<int> u0(width), u1(width), v0(height), v1(height);
  std::vector<float> a(width), b(height);
  for (int u = 0; u < width; ++u) {
    const double x = (u + 0.5) * small_width / width - 0.5;
    const double x_floor = std::floor(x);
    a[u] = static_cast<float>(x - x_floor);
    const int column = static_cast<int>(x_floor);
    u0[u] = (column % small_width + small_width) % small_width;
    u1[u] = (u0[u] + 1) % small_width;
  }
  for (int v = 0; v < height; ++v) {
    const double y = (v + 0.5) * small_height / height - 0.5;
    const double y_floor = std::floor(y);
    b[v] = static_cast<float>(y - y_floor);
    const int row = static_cast<int>(y_floor);
    v0[v] = std::clamp(row, 0, small_height - 1);
    v1[v] = std::clamp(row + 1, 0, small_height - 1);
  }
  cv::Mat small;
  for (int c = 0; c < kChannels; ++c) {
    const cv::Mat full = cv_bridge::AsMat(planes.channel[c]);
    cv::resize(full, small, cv::Size(small_width, small_height), 0, 0, cv::INTER_AREA);
    for (int v = 0; v < height; ++v) {
      const float* top = small.ptr<float>(v0[v]);
      const float* bottom = small.ptr<float>(v1[v]);
      float* out = planes.plane(c) + static_cast<std::size_t>(v) * width;
      for (int u = 0; u < width; ++u) {
        const float upper = top[u0[u]] + a[u] * (top[u1[u]] - top[u0[u]]);
        const float lower = bottom[u0[u]] + a[u] * (bottom[u1[u]] - bottom[u0[u]]);
        out[u] = upper + b[v] * (lower - upper);
      }
    }
  }
}

void CheckInputs(const DegradationModel& model, const Panorama& panorama) {
  ThrowIfInvalid(model.Validate());
  const PanoramaCamera& camera = panorama.camera;
  const ImageRgb8& rgb = panorama.rgb;
  if (rgb.channels != kChannels || rgb.width != camera.width || rgb.height != camera.height ||
      rgb.data.size() != static_cast<std::size_t>(rgb.width) * rgb.height * rgb.channels) {
    throw InputError("ApplyDegradations: panorama.rgb is " + std::to_string(rgb.width) + "x" +
                     std::to_string(rgb.height) + "x" + std::to_string(rgb.channels) +
                     ": expected " + std::to_string(camera.width) + "x" +
                     std::to_string(camera.height) + "x3 (the camera's size, RGB)");
  }
  const ImageF32& range = panorama.range;
  if (!range.empty() &&
      (range.width != camera.width || range.height != camera.height || range.channels != 1)) {
    throw InputError("ApplyDegradations: panorama.range is " + std::to_string(range.width) + "x" +
                     std::to_string(range.height) + "x" + std::to_string(range.channels) +
                     ": expected empty or " + std::to_string(camera.width) + "x" +
                     std::to_string(camera.height) + "x1");
  }
}

}  // namespace

double MotionBlurShiftPx(const PanoramaCamera& camera, const CameraMotion& motion,
                         double exposure_time_s, double x, double y, float range_m) {
  return Shift(camera.width / (2.0 * std::numbers::pi) * exposure_time_s, motion,
               std::sin(camera.BearingOfX(x) - motion.motion_bearing),
               std::cos(camera.ElevationOfY(y)), range_m);
}

ImageF32 LightingGainField(int width, int height, const DegradationModel& model,
                           std::mt19937_64& rng) {
  ThrowIfInvalid(model.Validate());
  ImageF32 field(width, height, 1, 1.0f);
  if (model.lighting_variation == 0.0 || width <= 0 || height <= 0) return field;
  // f(u, v) = sum_k a_k cos(2 pi ku_k x / W + phi_k) cos(2 pi kv_k y / H + psi_k) / sum_k a_k,
  // in [-1, 1]. Integer horizontal frequencies keep the field periodic across the seam.
  std::vector<std::vector<double>> across(kLightingHarmonics, std::vector<double>(width));
  std::vector<std::vector<double>> down(kLightingHarmonics, std::vector<double>(height));
  std::vector<double> amplitude(kLightingHarmonics);
  double amplitude_sum = 0.0;
  const int cycles = model.lighting_cycles;
  for (int k = 0; k < kLightingHarmonics; ++k) {
    const int cycles_u = std::min(cycles, static_cast<int>(Uniform01(rng) * (cycles + 1)));
    const double cycles_v = Uniform01(rng) * cycles;
    const double phase_u = 2.0 * std::numbers::pi * Uniform01(rng);
    const double phase_v = 2.0 * std::numbers::pi * Uniform01(rng);
    amplitude[k] = 1.0 - Uniform01(rng);  // (0, 1].
    amplitude_sum += amplitude[k];
    for (int u = 0; u < width; ++u) {
      across[k][u] = std::cos(2.0 * std::numbers::pi * cycles_u * (u + 0.5) / width + phase_u);
    }
    for (int v = 0; v < height; ++v) {
      down[k][v] = std::cos(2.0 * std::numbers::pi * cycles_v * (v + 0.5) / height + phase_v);
    }
  }
  const double scale = model.lighting_variation / amplitude_sum;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      double f = 0.0;
      for (int k = 0; k < kLightingHarmonics; ++k) f += amplitude[k] * across[k][u] * down[k][v];
      field.at(u, v) = static_cast<float>(1.0 + scale * f);
    }
  }
  return field;
}

void ApplyDegradations(const DegradationModel& model, const CameraMotion& motion,
                       std::mt19937_64& rng, Panorama& panorama) {
  CheckInputs(model, panorama);
  if (model.IsIdentity()) return;
  ImageRgb8& rgb = panorama.rgb;
  const int width = rgb.width;
  const int height = rgb.height;
  Planes planes = ToPlanes(rgb);

  if (model.lighting_variation > 0.0) {
    const ImageF32 gain = LightingGainField(width, height, model, rng);
    for (int c = 0; c < kChannels; ++c) {
      float* plane = planes.plane(c);
      for (std::size_t i = 0; i < gain.data.size(); ++i) plane[i] *= gain.data[i];
    }
  }
  if (model.exposure_time_s > 0.0) {
    MotionBlur(panorama.camera, motion, model, panorama.range, planes);
  }
  if (const double factor = model.ExposureFactor(); factor != 1.0) {
    for (ImageF32& plane : planes.channel) {
      for (float& value : plane.data) value = static_cast<float>(std::min(value * factor, 255.0));
    }
  }
  if (model.downsample_factor > 1.0) LowerResolution(model.downsample_factor, planes);
  if (model.gamma != 1.0) {
    const ToneCurve tone(model.gamma);
    for (ImageF32& plane : planes.channel) {
      for (float& value : plane.data) value = tone(value);
    }
  }

  // Noise and rounding, interleaved in pixel order so the draws follow the image's layout.
  const bool noisy = model.gaussian_sigma > 0.0 || model.shot_noise_scale > 0.0;
  const double read_variance = model.gaussian_sigma * model.gaussian_sigma;
  StandardNormal normal;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      for (int c = 0; c < kChannels; ++c) {
        double value = planes.at(c, u, v);
        if (noisy) {
          const double variance = read_variance + model.shot_noise_scale * std::max(value, 0.0);
          value += std::sqrt(variance) * normal(rng);
        }
        rgb.at(u, v, c) =
            static_cast<std::uint8_t>(std::clamp(std::floor(value + 0.5), 0.0, 255.0));
      }
    }
  }
}

Panorama Degraded(const Panorama& panorama, const DegradationModel& model,
                  const CameraMotion& motion, std::mt19937_64& rng) {
  Panorama copy = panorama;
  ApplyDegradations(model, motion, rng, copy);
  return copy;
}

}  // namespace semloc::sim
