#include "sim/degradation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/random.h"
#include "sim/internal/counter_normals.h"
#include "sim/internal/degradation_rows.h"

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
// Holds the image between the row passes when lowering the resolution mixes rows.
struct Planes {
  int width = 0;
  int height = 0;
  std::array<ImageF32, kChannels> channel;

  float* plane(int c) { return channel[c].data.data(); }
  float* row(int c, int v) { return plane(c) + static_cast<std::size_t>(v) * width; }
};

// Step 1's field as a sum of separable harmonics, evaluated a row at a time:
// f(u, v) = sum_k a_k cos(2 pi ku_k x / W + phi_k) cos(2 pi kv_k y / H + psi_k) / sum_k a_k, in
// [-1, 1], and G = 1 + lighting_variation * f. Integer horizontal frequencies keep the field
// periodic across the seam.
class LightingField {
 public:
  LightingField(int width, int height, const DegradationModel& model, std::mt19937_64& rng)
      : width_(width),
        across_(kLightingHarmonics * static_cast<std::size_t>(width)),
        down_(kLightingHarmonics * static_cast<std::size_t>(height)) {
    std::array<double, kLightingHarmonics> amplitude{};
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
        across_[k * width + u] = static_cast<float>(
            std::cos(2.0 * std::numbers::pi * cycles_u * (u + 0.5) / width + phase_u));
      }
      for (int v = 0; v < height; ++v) {
        down_[k * height + v] =
            std::cos(2.0 * std::numbers::pi * cycles_v * (v + 0.5) / height + phase_v);
      }
    }
    height_ = height;
    for (int k = 0; k < kLightingHarmonics; ++k) {
      weight_[k] = model.lighting_variation * amplitude[k] / amplitude_sum;
    }
  }

  // G(u, v) for u = 0 .. width - 1 into `gain`.
  void Row(int v, float* gain) const {
    std::fill(gain, gain + width_, 1.0f);
    for (int k = 0; k < kLightingHarmonics; ++k) {
      const float c = static_cast<float>(weight_[k] * down_[k * height_ + v]);
      internal::AddScaledRow(c, across_.data() + static_cast<std::size_t>(k) * width_, width_,
                             gain);
    }
  }

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> across_;  // cos(2 pi ku_k x / W + phi_k), harmonic-major.
  std::vector<double> down_;   // cos(2 pi kv_k y / H + psi_k), harmonic-major.
  std::array<double, kLightingHarmonics> weight_{};  // lighting_variation * a_k / sum a.
};

// Step 2 on one row. Each pixel becomes the mean of its row over [x - L/2, x + L/2] (x its
// centre, L its signed shift), the row taken as piecewise constant and periodic (the seam
// wraps). Integrated exactly over the row padded by `pad` columns of wrap on either side
// (pad > max_motion_blur_px / 2 + 1); a one-pixel line spreads over exactly the columns its
// window touches.
class RowBlur {
 public:
  RowBlur(const PanoramaCamera& camera, const CameraMotion& motion, const DegradationModel& model)
      : camera_(camera),
        motion_(motion),
        model_(model),
        width_(camera.width),
        pad_(static_cast<int>(std::ceil(model.max_motion_blur_px / 2.0)) + 2),
        px_per_rad_s_(camera.width / (2.0 * std::numbers::pi) * model.exposure_time_s),
        sin_relative_(camera.width) {
    for (int u = 0; u < width_; ++u) {
      sin_relative_[u] = std::sin(camera.BearingOfColumn(u) - motion.motion_bearing);
    }
  }

  // Scratch of one thread.
  struct Scratch {
    std::vector<double> shift, first_weight, last_weight, inverse_length;
    std::vector<int> first, last;
    std::vector<float> ext;
  };

  void Apply(int v, const float* range_row, std::array<float*, kChannels> rows,
             Scratch& scratch) const {
    const int width = width_;
    scratch.shift.resize(width);
    const internal::ShiftRow shift{.px_per_rad_s = px_per_rad_s_,
                                   .angular_speed = motion_.angular_speed,
                                   .linear_speed = motion_.linear_speed,
                                   .cos_elevation = std::cos(camera_.ElevationOfRow(v)),
                                   .max_shift_px = model_.max_motion_blur_px};
    internal::BlurShiftRow(shift, sin_relative_.data(), range_row, width, scratch.shift.data());
    // Each pixel's window in ext's columns (ext's column i = the periodic row at column
    // i - pad): the partial columns at its ends, weighted, and the whole ones between. Summed
    // directly, as a blur is a few pixels long (at most max_motion_blur_px), rather than from a
    // prefix sum whose float rounding would grow with the row.
    for (auto* buffer : {&scratch.first_weight, &scratch.last_weight, &scratch.inverse_length}) {
      buffer->resize(width);
    }
    scratch.first.resize(width);
    scratch.last.resize(width);
    const internal::BlurWindows windows{scratch.first.data(), scratch.last.data(),
                                        scratch.first_weight.data(), scratch.last_weight.data(),
                                        scratch.inverse_length.data()};
    internal::BlurWindowRow(scratch.shift.data(), width, pad_, windows);
    scratch.ext.resize(static_cast<std::size_t>(width + 2 * pad_) * kChannels);
    internal::InterleavePadded(rows[0], rows[1], rows[2], width, pad_, scratch.ext.data());
    internal::BlurRow(scratch.ext.data(), windows, width, rows[0], rows[1], rows[2]);
  }

 private:
  const PanoramaCamera& camera_;
  const CameraMotion& motion_;
  const DegradationModel& model_;
  int width_;
  int pad_;
  double px_per_rad_s_;
  std::vector<double> sin_relative_;
};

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

// One thread's scratch for degrading rows.
struct RowScratch {
  std::vector<float> rows;  // three planar rows when the image is not held in planes.
  std::vector<float> gain;
  std::vector<float> interleaved;
  RowBlur::Scratch blur;
  std::vector<float> noise;
};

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
  const LightingField lighting(width, height, model, rng);
  for (int v = 0; v < height; ++v) {
    lighting.Row(v, field.data.data() + static_cast<std::size_t>(v) * width);
  }
  return field;
}

namespace {

// The stages of one frame, set up once (the frame's draws made, in a fixed order: the lighting
// field's harmonics, then one seed from which every row's noise is seeded) and then applied a
// row at a time, in any order and on any thread.
class RowStages {
 public:
  RowStages(const DegradationModel& model, const CameraMotion& motion, std::mt19937_64& rng,
            Panorama& panorama)
      : panorama_(panorama),
        width_(panorama.rgb.width),
        noisy_(model.gaussian_sigma > 0.0 || model.shot_noise_scale > 0.0),
        factor_(static_cast<float>(model.ExposureFactor())),
        read_variance_(static_cast<float>(model.gaussian_sigma * model.gaussian_sigma)),
        shot_(static_cast<float>(model.shot_noise_scale)) {
    if (model.lighting_variation > 0.0) lighting_.emplace(width_, panorama.rgb.height, model, rng);
    noise_seed_ = noisy_ ? rng() : 0;
    if (model.exposure_time_s > 0.0) blur_.emplace(panorama.camera, motion, model);
    if (model.gamma != 1.0) tone_.emplace(model.gamma);
  }

  // Steps 1-3 of row v, from the 8-bit image into rows[c].
  void BeforeResize(int v, std::array<float*, kChannels> rows, RowScratch& scratch) const {
    const int width = width_;
    const std::uint8_t* in = panorama_.rgb.data.data() + std::size_t(v) * width * kChannels;
    internal::SplitRgbRow(in, width, rows[0], rows[1], rows[2]);
    if (lighting_) {
      scratch.gain.resize(width);
      lighting_->Row(v, scratch.gain.data());
      for (float* row : rows) internal::MultiplyRow(scratch.gain.data(), width, row);
    }
    if (blur_) {
      const ImageF32& range = panorama_.range;
      const float* range_row = range.empty() ? nullptr : range.data.data() + std::size_t(v) * width;
      blur_->Apply(v, range_row, rows, scratch.blur);
    }
    if (factor_ != 1.0f) {
      for (float* row : rows) internal::ExposeRow(factor_, width, row);
    }
  }

  // Steps 5-7 of row v, from rows[c] into the 8-bit image. Noise is drawn in pixel order.
  void AfterResize(int v, std::array<float*, kChannels> rows, RowScratch& scratch) const {
    const int width = width_;
    if (tone_) {
      for (float* row : rows) {
        for (int u = 0; u < width; ++u) row[u] = (*tone_)(row[u]);
      }
    }
    // Interleaved first, so the noise and rounding run as one flat loop.
    const int n = width * kChannels;
    scratch.interleaved.resize(n);
    internal::InterleaveRow(rows[0], rows[1], rows[2], width, scratch.interleaved.data());
    const float* normal = nullptr;
    if (noisy_) {
      scratch.noise.resize(n);
      internal::FillCounterNormals(SplitMix64(noise_seed_ + static_cast<std::uint64_t>(v)), n,
                                   scratch.noise.data());
      normal = scratch.noise.data();
    }
    std::uint8_t* out = panorama_.rgb.data.data() + std::size_t(v) * width * kChannels;
    internal::NoisyLevelsRow(scratch.interleaved.data(), normal, read_variance_, shot_, n, out);
  }

 private:
  Panorama& panorama_;
  int width_;
  bool noisy_;
  float factor_, read_variance_, shot_;
  std::uint64_t noise_seed_ = 0;
  std::optional<LightingField> lighting_;
  std::optional<RowBlur> blur_;
  std::optional<ToneCurve> tone_;
};

}  // namespace

void ApplyDegradations(const DegradationModel& model, const CameraMotion& motion,
                       std::mt19937_64& rng, Panorama& panorama) {
  CheckInputs(model, panorama);
  if (model.IsIdentity()) return;
  const int width = panorama.rgb.width;
  const int height = panorama.rgb.height;
  const RowStages stages(model, motion, rng, panorama);
  if (model.downsample_factor <= 1.0) {
    // One pass over the rows, each in its thread's scratch: nothing crosses rows.
    cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& range) {
      RowScratch scratch;
      scratch.rows.resize(static_cast<std::size_t>(width) * kChannels);
      const std::array<float*, kChannels> rows = {scratch.rows.data(), scratch.rows.data() + width,
                                                  scratch.rows.data() + 2 * width};
      for (int v = range.start; v < range.end; ++v) {
        stages.BeforeResize(v, rows, scratch);
        stages.AfterResize(v, rows, scratch);
      }
    });
    return;
  }
  // Lower resolution mixes rows: the image is held in planes between the two passes.
  Planes planes{width, height, {}};
  for (ImageF32& plane : planes.channel) plane = ImageF32(width, height, 1);
  const auto each_row = [&](auto stage) {
    cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& range) {
      RowScratch scratch;
      for (int v = range.start; v < range.end; ++v) {
        (stages.*stage)(v, {planes.row(0, v), planes.row(1, v), planes.row(2, v)}, scratch);
      }
    });
  };
  each_row(&RowStages::BeforeResize);
  LowerResolution(model.downsample_factor, planes);
  each_row(&RowStages::AfterResize);
}

Panorama Degraded(const Panorama& panorama, const DegradationModel& model,
                  const CameraMotion& motion, std::mt19937_64& rng) {
  Panorama copy = panorama;
  ApplyDegradations(model, motion, rng, copy);
  return copy;
}

}  // namespace semloc::sim
