// Image degradations (sim/degradation.h): each stage against its analytic model.
#include "sim/degradation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/core/utility.hpp>
#include <random>

#include "core/error.h"

namespace semloc::sim {
namespace {

using ::testing::HasSubstr;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kPi = std::numbers::pi;

Panorama FlatPanorama(int width, int height, std::uint8_t grey, float range_m = kInf) {
  Panorama panorama;
  panorama.camera.width = width;
  panorama.camera.height = height;
  panorama.rgb = ImageRgb8(width, height, 3, grey);
  panorama.range = ImageF32(width, height, 1, range_m);
  panorama.class_id = ImageU16(width, height, 1, 0);
  panorama.instance_id = ImageU16(width, height, 1, 0);
  return panorama;
}

// Independent uniform levels in [low, high] in every pixel and channel.
Panorama NoisePanorama(int width, int height, int low, int high, std::uint64_t seed) {
  Panorama panorama = FlatPanorama(width, height, 0);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> level(low, high);
  for (std::uint8_t& value : panorama.rgb.data) value = static_cast<std::uint8_t>(level(rng));
  return panorama;
}

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

// Mean and variance of every channel value in rows [row_begin, row_end).
Moments MomentsOf(const ImageRgb8& image, int row_begin = 0, int row_end = -1) {
  if (row_end < 0) row_end = image.height;
  double sum = 0.0, sum_sq = 0.0;
  std::size_t n = 0;
  for (int v = row_begin; v < row_end; ++v) {
    for (int u = 0; u < image.width; ++u) {
      for (int c = 0; c < 3; ++c) {
        const double value = image.at(u, v, c);
        sum += value;
        sum_sq += value * value;
        ++n;
      }
    }
  }
  const double mean = sum / n;
  return {mean, sum_sq / n - mean * mean};
}

Moments Degrade(Panorama panorama, const DegradationModel& options, std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  ApplyDegradations(options, {}, rng, panorama);
  return MomentsOf(panorama.rgb);
}

TEST(Degradations, TheDefaultModelLeavesTheImageByteIdenticalAndDrawsNothing) {
  const Panorama input = NoisePanorama(256, 64, 0, 255, 1);
  Panorama output = input;
  std::mt19937_64 rng(5), untouched(5);
  const DegradationModel options;
  EXPECT_TRUE(options.IsIdentity());
  ApplyDegradations(options, {.linear_speed = 1.5, .angular_speed = 0.8}, rng, output);
  EXPECT_EQ(output.rgb, input.rgb);
  EXPECT_EQ(rng(), untouched());
}

TEST(Degradations, AnExposureWithoutMotionLeavesTheImageByteIdentical) {
  const Panorama input = NoisePanorama(256, 64, 0, 255, 2);
  Panorama output = input;
  std::mt19937_64 rng(5);
  ApplyDegradations({.exposure_time_s = 0.05}, {}, rng, output);
  EXPECT_EQ(output.rgb, input.rgb);
}

TEST(Degradations, GroundTruthChannelsStayExact) {
  Panorama input = NoisePanorama(256, 64, 0, 255, 3);
  for (std::size_t i = 0; i < input.range.data.size(); ++i) {
    input.range.data[i] = 1.0f + static_cast<float>(i % 97) * 0.1f;
    input.class_id.data[i] = static_cast<std::uint16_t>(i % 5);
    input.instance_id.data[i] = static_cast<std::uint16_t>(i % 11);
  }
  const DegradationModel options{.exposure_time_s = 0.03,
                                 .gaussian_sigma = 2.0,
                                 .shot_noise_scale = 0.2,
                                 .exposure_gain = 1.1,
                                 .gamma = 1.1,
                                 .downsample_factor = 1.5,
                                 .lighting_variation = 0.1};
  std::mt19937_64 rng(9);
  const Panorama output =
      Degraded(input, options, {.linear_speed = 1.0, .angular_speed = 0.5}, rng);
  EXPECT_NE(output.rgb, input.rgb);
  EXPECT_EQ(output.range, input.range);
  EXPECT_EQ(output.class_id, input.class_id);
  EXPECT_EQ(output.instance_id, input.instance_id);
  EXPECT_EQ(output.camera.width, input.camera.width);
}

TEST(Degradations, GaussianNoiseHasTheConfiguredStandardDeviationOnFlatGrey) {
  for (const double sigma : {2.0, 5.0, 12.0}) {
    const Moments moments = Degrade(FlatPanorama(512, 256, 128), {.gaussian_sigma = sigma});
    EXPECT_NEAR(std::sqrt(moments.variance), sigma, 0.05 * sigma) << "sigma " << sigma;
    // Unbiased: within four standard errors of the mean.
    EXPECT_NEAR(moments.mean, 128.0, 4.0 * sigma / std::sqrt(512.0 * 256 * 3)) << "sigma " << sigma;
  }
}

TEST(Degradations, ShotNoiseVarianceIsTheScaleTimesTheSignal) {
  const double scale = 0.5;
  for (const int level : {16, 64, 192}) {
    const Moments moments = Degrade(FlatPanorama(512, 256, level), {.shot_noise_scale = scale});
    // Rounding to whole levels adds 1/12 to the variance.
    const double expected = scale * level + 1.0 / 12.0;
    EXPECT_NEAR(moments.variance, expected, 0.05 * expected) << "level " << level;
    EXPECT_NEAR(moments.mean, level, 0.05) << "level " << level;
  }
}

// A 256 x 1 ramp: column u holds level u in every channel.
Panorama Ramp() {
  Panorama panorama = FlatPanorama(256, 1, 0);
  for (int u = 0; u < 256; ++u) {
    for (int c = 0; c < 3; ++c) panorama.rgb.at(u, 0, c) = static_cast<std::uint8_t>(u);
  }
  return panorama;
}

TEST(Degradations, ExposureGainAndEvScaleLevelsAndSaturate) {
  struct Case {
    double gain, ev, factor;
  };
  for (const Case& test :
       {Case{1.5, -1.0, 0.75}, Case{1.0, 1.0, 2.0}, Case{0.8, 0.5, 0.8 * std::numbers::sqrt2}}) {
    Panorama panorama = Ramp();
    std::mt19937_64 rng(1);
    ApplyDegradations({.exposure_gain = test.gain, .exposure_ev = test.ev}, {}, rng, panorama);
    for (int u = 0; u < 256; ++u) {
      const double expected = std::min(255.0, u * test.factor);
      ASSERT_NEAR(panorama.rgb.at(u, 0, 1), expected, 1.0)
          << "level " << u << " gain " << test.gain << " ev " << test.ev;
    }
  }
}

TEST(Degradations, GammaMapsLevelsByThePowerCurve) {
  for (const double gamma : {2.2, 0.45}) {
    Panorama panorama = Ramp();
    std::mt19937_64 rng(1);
    ApplyDegradations({.gamma = gamma}, {}, rng, panorama);
    for (int u = 0; u < 256; ++u) {
      ASSERT_NEAR(panorama.rgb.at(u, 0, 0), 255.0 * std::pow(u / 255.0, gamma), 1.0)
          << "level " << u << " gamma " << gamma;
    }
  }
  // Spot values: 128 -> 56.0 at gamma 2.2.
  Panorama grey = FlatPanorama(4, 1, 128);
  std::mt19937_64 rng(1);
  ApplyDegradations({.gamma = 2.2}, {}, rng, grey);
  EXPECT_NEAR(grey.rgb.at(0, 0, 0), 56, 1);
}

// A black panorama with one white column.
Panorama Line(int width, int height, int column, float range_m = kInf) {
  Panorama panorama = FlatPanorama(width, height, 0, range_m);
  for (int v = 0; v < height; ++v) {
    for (int c = 0; c < 3; ++c) panorama.rgb.at(column, v, c) = 255;
  }
  return panorama;
}

// How a 255-level one-pixel line blurred over `length_px` columns spreads in row v (channel 0):
// the columns that hold at least half the level of a fully covered column (a box of length L
// covers 2 floor(L / 2) + 1 of them, within 1 of L), and the sum of all levels.
std::pair<int, int> Spread(const ImageRgb8& image, int v, double length_px) {
  const double half_level = 0.5 * 255.0 / std::max(length_px, 1.0);
  int columns = 0, sum = 0;
  for (int u = 0; u < image.width; ++u) {
    columns += image.at(u, v, 0) >= half_level;
    sum += image.at(u, v, 0);
  }
  return {columns, sum};
}

TEST(MotionBlur, RotationSpreadsAVerticalLineOverOmegaTimesExposureColumns) {
  const int width = 1024;
  const double omega = 1.0, exposure = 0.05;
  const double length_px = omega * exposure * width / (2.0 * kPi);  // 8.15 columns.
  Panorama panorama = Line(width, 8, 500);
  std::mt19937_64 rng(1);
  ApplyDegradations({.exposure_time_s = exposure}, {.angular_speed = omega}, rng, panorama);
  for (int v = 0; v < 8; ++v) {
    const auto [columns, sum] = Spread(panorama.rgb, v, length_px);
    // The line covers L columns and keeps its energy.
    EXPECT_NEAR(columns, length_px, 1.0) << "row " << v;
    EXPECT_NEAR(sum, 255, 5) << "row " << v;
  }
  // The blur is centred on the line: the columns either side match.
  EXPECT_EQ(panorama.rgb.at(500 - 3, 0, 0), panorama.rgb.at(500 + 3, 0, 0));
  EXPECT_NEAR(panorama.rgb.at(500, 0, 0), 255.0 / length_px, 1.0);
}

TEST(MotionBlur, RotationBlurWrapsAcrossTheSeam) {
  const int width = 1024;
  const double omega = -2.0, exposure = 0.04;  // clockwise: the sign does not change the length.
  const double length_px = std::abs(omega) * exposure * width / (2.0 * kPi);  // 13.0 columns.
  Panorama panorama = Line(width, 4, 1);
  std::mt19937_64 rng(1);
  ApplyDegradations({.exposure_time_s = exposure}, {.angular_speed = omega}, rng, panorama);
  const auto [columns, sum] = Spread(panorama.rgb, 2, length_px);
  EXPECT_NEAR(columns, length_px, 1.0);
  EXPECT_NEAR(sum, 255, 5);
  // Half of the blur lands at the far end of the panorama.
  EXPECT_GT(panorama.rgb.at(width - 1, 2, 0), 0);
  EXPECT_GT(panorama.rgb.at(width - 4, 2, 0), 0);
  EXPECT_EQ(panorama.rgb.at(width - 9, 2, 0), 0);
  EXPECT_GT(panorama.rgb.at(7, 2, 0), 0);
  EXPECT_EQ(panorama.rgb.at(10, 2, 0), 0);
}

TEST(MotionBlur, TranslationShiftFollowsSpeedTimesSineOverRange) {
  PanoramaCamera camera;
  camera.width = 1024;
  camera.height = 256;  // elevations symmetric, so the middle row looks level.
  const CameraMotion forward{.linear_speed = 1.0};
  const double t = 0.05, y = 128.0;
  const double px_per_rad = 1024 / (2.0 * kPi);
  // Left of the robot (bearing +90 deg, column 256) at 2 m: bearing rate v / rho = 0.5 rad/s,
  // backwards across the image (towards larger u as bearing falls).
  EXPECT_NEAR(MotionBlurShiftPx(camera, forward, t, 256.0, y, 2.0f), -px_per_rad * 0.5 * t, 1e-9);
  // Right of it the scene streams the other way.
  EXPECT_NEAR(MotionBlurShiftPx(camera, forward, t, 768.0, y, 2.0f), px_per_rad * 0.5 * t, 1e-9);
  // Dead ahead and behind nothing moves, nor at infinite range.
  EXPECT_NEAR(MotionBlurShiftPx(camera, forward, t, 512.0, y, 2.0f), 0.0, 1e-9);
  EXPECT_NEAR(MotionBlurShiftPx(camera, forward, t, 0.0, y, 2.0f), 0.0, 1e-9);
  EXPECT_EQ(MotionBlurShiftPx(camera, forward, t, 256.0, y, kInf), 0.0);
  // 45 deg off the motion at 4 m: sin(45 deg) / 4.
  EXPECT_NEAR(MotionBlurShiftPx(camera, forward, t, 384.0, y, 4.0f),
              -px_per_rad * std::sin(kPi / 4) / 4.0 * t, 1e-9);
  // Sideways motion (motion_bearing +90 deg): now the left side is the focus of expansion.
  const CameraMotion sideways{.linear_speed = 1.0, .motion_bearing = kPi / 2};
  EXPECT_NEAR(MotionBlurShiftPx(camera, sideways, t, 256.0, y, 2.0f), 0.0, 1e-9);
  EXPECT_NEAR(MotionBlurShiftPx(camera, sideways, t, 512.0, y, 2.0f), px_per_rad * 0.5 * t, 1e-9);
  // Off the horizon the horizontal distance is range * cos(elevation).
  const double y_up = 20.0;
  EXPECT_NEAR(MotionBlurShiftPx(camera, forward, t, 256.0, y_up, 2.0f),
              -px_per_rad * 0.5 / std::cos(camera.ElevationOfY(y_up)) * t, 1e-9);
}

TEST(MotionBlur, TranslationBlursLinesBesideTheRobotAndNotAhead) {
  const int width = 1024, height = 5;
  const double t = 0.1;
  const double length_px = width / (2.0 * kPi) * (1.0 / 2.0) * t;  // 1 m/s at 2 m: 8.15 px.
  Panorama side = Line(width, height, 256, 2.0f);
  Panorama ahead = Line(width, height, 512, 2.0f);
  const DegradationModel options{.exposure_time_s = t};
  std::mt19937_64 rng(1);
  ApplyDegradations(options, {.linear_speed = 1.0}, rng, side);
  ApplyDegradations(options, {.linear_speed = 1.0}, rng, ahead);
  // Row 2 looks at the horizon, where the horizontal distance is the range.
  EXPECT_NEAR(Spread(side.rgb, 2, length_px).first, length_px, 1.0);
  EXPECT_NEAR(Spread(side.rgb, 2, length_px).second, 255, 5);
  EXPECT_EQ(Spread(ahead.rgb, 2, 1.0).first, 1);
  EXPECT_EQ(ahead.rgb.at(512, 2, 0), 255);
}

TEST(MotionBlur, TheBlurLengthIsCappedAtMaxMotionBlurPx) {
  Panorama panorama = Line(1024, 2, 300, 0.05f);  // 5 cm from the camera.
  std::mt19937_64 rng(1);
  ApplyDegradations({.exposure_time_s = 0.1, .max_motion_blur_px = 20.0}, {.linear_speed = 1.0},
                    rng, panorama);
  EXPECT_NEAR(Spread(panorama.rgb, 0, 20.0).first, 20, 1);
}

// Per dimension, the mean of a^2 + (1 - a)^2 over the interpolation phases a of bilinear
// upsampling by an integer factor (sample x = (u + 0.5) / f - 0.5): the variance a unit-variance
// white noise keeps through the interpolation.
double InterpolationVarianceFactor(int factor) {
  double sum = 0.0;
  for (int u = 0; u < factor; ++u) {
    const double x = (u + 0.5) / factor - 0.5;
    const double a = x - std::floor(x);
    sum += a * a + (1 - a) * (1 - a);
  }
  return sum / factor;
}

TEST(LowerResolution, ReducesWhiteNoiseEnergyByTheAreaAndInterpolationFactors) {
  const int width = 1024, height = 256;
  const Panorama input = NoisePanorama(width, height, 64, 192, 11);
  const double input_variance = MomentsOf(input.rgb).variance;  // about 1387.
  for (const int factor : {2, 4}) {
    Panorama output = input;
    std::mt19937_64 rng(1);
    ApplyDegradations({.downsample_factor = static_cast<double>(factor)}, {}, rng, output);
    // Area averaging of f x f independent pixels divides the variance by f^2; bilinear
    // interpolation keeps m^2 of it (m per dimension), rounding adds 1/12. Rows next to the top
    // and bottom are left out: interpolation clamps there.
    const double m = InterpolationVarianceFactor(factor);
    const double expected = input_variance / (factor * factor) * m * m + 1.0 / 12.0;
    const double measured = MomentsOf(output.rgb, factor, height - factor).variance;
    EXPECT_NEAR(measured, expected, 0.05 * expected) << "factor " << factor;
    EXPECT_EQ(output.rgb.width, width);
    EXPECT_EQ(output.rgb.height, height);
  }
}

TEST(LowerResolution, AColumnPatternAtTheNewNyquistVanishes) {
  Panorama panorama = FlatPanorama(512, 64, 0);
  for (int v = 0; v < 64; ++v) {
    for (int u = 0; u < 512; u += 2) {
      for (int c = 0; c < 3; ++c) panorama.rgb.at(u, v, c) = 200;
    }
  }
  std::mt19937_64 rng(1);
  ApplyDegradations({.downsample_factor = 2.0}, {}, rng, panorama);
  const Moments moments = MomentsOf(panorama.rgb);
  EXPECT_NEAR(moments.mean, 100.0, 0.01);
  EXPECT_LT(moments.variance, 1e-9);  // was 100^2.
}

TEST(LightingVariation, GainFieldIsBoundedSmoothAndPeriodicAcrossTheSeam) {
  const int width = 1024, height = 256;
  const DegradationModel options{.lighting_variation = 0.2, .lighting_cycles = 3};
  std::mt19937_64 rng(4);
  const ImageF32 gain = LightingGainField(width, height, options, rng);
  // Each harmonic's slope is at most 2 pi cycles per width (or height), and they are averaged.
  const double max_step_u = 0.2 * 2.0 * kPi * 3 / width * 1.001;
  const double max_step_v = 0.2 * 2.0 * kPi * 3 / height * 1.001;
  double sum = 0.0, sum_sq = 0.0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double g = gain.at(u, v);
      ASSERT_GE(g, 0.8 - 1e-6);
      ASSERT_LE(g, 1.2 + 1e-6);
      ASSERT_LE(std::abs(g - gain.at((u + 1) % width, v)), max_step_u) << u << "," << v;
      if (v + 1 < height) {
        ASSERT_LE(std::abs(g - gain.at(u, v + 1)), max_step_v) << u << "," << v;
      }
      sum += g;
      sum_sq += g * g;
    }
  }
  const double n = static_cast<double>(width) * height;
  const double std_dev = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
  EXPECT_GT(std_dev, 0.01);  // a visible variation, not a flat field.
}

TEST(LightingVariation, MultipliesFlatGreyByTheGainField) {
  const DegradationModel options{.lighting_variation = 0.3};
  std::mt19937_64 field_rng(6), image_rng(6);
  const ImageF32 gain = LightingGainField(128, 32, options, field_rng);
  Panorama panorama = FlatPanorama(128, 32, 100);
  ApplyDegradations(options, {}, image_rng, panorama);
  for (int v = 0; v < 32; ++v) {
    for (int u = 0; u < 128; ++u) ASSERT_NEAR(panorama.rgb.at(u, v, 2), 100.0 * gain.at(u, v), 0.5);
  }
}

DegradationModel EveryStage() {
  return {.exposure_time_s = 0.02,
          .gaussian_sigma = 1.5,
          .shot_noise_scale = 0.1,
          .exposure_gain = 0.9,
          .exposure_ev = 0.2,
          .gamma = 1.05,
          .downsample_factor = 1.25,
          .lighting_variation = 0.1};
}

TEST(Degradations, SameSeedGivesIdenticalBytesAndAnotherSeedDiffers) {
  const Panorama input = NoisePanorama(512, 128, 0, 255, 21);
  const CameraMotion motion{.linear_speed = 1.0, .angular_speed = 0.3};
  std::mt19937_64 a(100), b(100), c(101);
  const Panorama first = Degraded(input, EveryStage(), motion, a);
  const Panorama again = Degraded(input, EveryStage(), motion, b);
  const Panorama other = Degraded(input, EveryStage(), motion, c);
  EXPECT_EQ(first.rgb, again.rgb);
  EXPECT_NE(first.rgb, other.rgb);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < first.rgb.data.size(); ++i) {
    differing += first.rgb.data[i] != other.rgb.data[i];
  }
  EXPECT_GT(differing, first.rgb.data.size() / 4);
}

// Rows are degraded on OpenCV's threads, each row's noise seeded from one draw: the bytes do
// not depend on how many threads share the work, with and without the resolution stage.
TEST(Degradations, TheBytesDoNotDependOnTheThreadCount) {
  const Panorama input = NoisePanorama(512, 128, 0, 255, 23);
  const CameraMotion motion{.linear_speed = 1.0, .angular_speed = 0.3};
  for (const double downsample : {1.0, 2.0}) {
    DegradationModel model = EveryStage();
    model.downsample_factor = downsample;
    std::vector<Panorama> out;
    for (const int threads : {1, 2, 4}) {
      cv::setNumThreads(threads);
      std::mt19937_64 rng(5);
      out.push_back(Degraded(input, model, motion, rng));
    }
    cv::setNumThreads(-1);
    EXPECT_EQ(out[0].rgb, out[1].rgb) << "downsample " << downsample;
    EXPECT_EQ(out[0].rgb, out[2].rgb) << "downsample " << downsample;
  }
}

TEST(DegradationModel, ValidateReportsEveryViolation) {
  const DegradationModel options{.exposure_time_s = -0.1,
                                 .max_motion_blur_px = 0.5,
                                 .gaussian_sigma = -1.0,
                                 .shot_noise_scale = std::nan(""),
                                 .exposure_gain = 0.0,
                                 .exposure_ev = std::numeric_limits<double>::infinity(),
                                 .gamma = -2.0,
                                 .downsample_factor = 0.5,
                                 .lighting_variation = 1.0,
                                 .lighting_cycles = 0};
  const std::string message = options.Validate();
  EXPECT_THAT(message, HasSubstr("DegradationModel.exposure_time_s = -0.1: must be >= 0"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.max_motion_blur_px = 0.5: must be >= 1"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.gaussian_sigma = -1: must be >= 0"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.shot_noise_scale = nan: must be >= 0"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.exposure_gain = 0: must be > 0"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.exposure_ev = inf: must be finite"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.gamma = -2: must be > 0"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.downsample_factor = 0.5: must be >= 1"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.lighting_variation = 1: must be in [0, 1)"));
  EXPECT_THAT(message, HasSubstr("DegradationModel.lighting_cycles = 0: must be in [1, 64]"));
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 10);
  EXPECT_EQ(DegradationModel{}.Validate(), "");
  EXPECT_EQ(EveryStage().Validate(), "");
}

TEST(Degradations, ApplyThrowsOnAnInvalidModelAndMismatchedImages) {
  Panorama panorama = FlatPanorama(64, 16, 100);
  std::mt19937_64 rng(1);
  EXPECT_THROW(ApplyDegradations({.gamma = 0.0}, {}, rng, panorama), InputError);
  Panorama wrong_rgb = panorama;
  wrong_rgb.rgb = ImageRgb8(32, 16, 3);
  try {
    ApplyDegradations({}, {}, rng, wrong_rgb);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("panorama.rgb is 32x16x3: expected 64x16x3"));
  }
  Panorama wrong_range = panorama;
  wrong_range.range = ImageF32(64, 8, 1);
  EXPECT_THROW(ApplyDegradations({.exposure_time_s = 0.1}, {}, rng, wrong_range), InputError);
  // Without a range image translation has nothing to blur (every point infinitely far).
  Panorama no_range = Line(64, 4, 16);
  no_range.range = ImageF32();
  const ImageRgb8 before = no_range.rgb;
  ApplyDegradations({.exposure_time_s = 0.1}, {.linear_speed = 2.0}, rng, no_range);
  EXPECT_EQ(no_range.rgb, before);
}

}  // namespace
}  // namespace semloc::sim
