#include "multimodal/patch_features.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"

namespace semloc::multimodal {
namespace {

ImageF32 RandomImage(int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 255.0f);
  ImageF32 image(width, height, 1);
  for (float& v : image.data) v = value(rng);
  return image;
}

ImageF32 Crop(const ImageF32& image, int x, int y, int w, int h) {
  ImageF32 out(w, h, 1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) out.at(u, v) = image.at(x + u, y + v);
  }
  return out;
}

// Zero-mean normalized cross-correlation of `patch` with its top-left at (x, y), by loops.
double LoopNcc(const ImageF32& image, const ImageF32& patch, int x, int y) {
  const int n = patch.width * patch.height;
  double mi = 0.0, mp = 0.0;
  for (int v = 0; v < patch.height; ++v) {
    for (int u = 0; u < patch.width; ++u) {
      mi += image.at(x + u, y + v);
      mp += patch.at(u, v);
    }
  }
  mi /= n;
  mp /= n;
  double num = 0.0, si = 0.0, sp = 0.0;
  for (int v = 0; v < patch.height; ++v) {
    for (int u = 0; u < patch.width; ++u) {
      const double a = image.at(x + u, y + v) - mi, b = patch.at(u, v) - mp;
      num += a * b;
      si += a * a;
      sp += b * b;
    }
  }
  return num / std::sqrt(si * sp);
}

TEST(NormalizedCrossCorrelation, MatchesALoopAndIsOneWhereThePatchWasCut) {
  const ImageF32 image = RandomImage(40, 30, 1);
  const ImageF32 patch = Crop(image, 11, 7, 6, 5);
  const ImageF32 ncc = NormalizedCrossCorrelation(image, patch);
  ASSERT_EQ(ncc.width, 35);
  ASSERT_EQ(ncc.height, 26);
  EXPECT_NEAR(ncc.at(11, 7), 1.0, 1e-5);
  double worst = 0.0;
  for (int y = 0; y < ncc.height; y += 3) {
    for (int x = 0; x < ncc.width; x += 2) {
      worst = std::max(worst, std::abs(ncc.at(x, y) - LoopNcc(image, patch, x, y)));
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(NormalizedCrossCorrelation, IsZeroOnFlatImage) {
  const ImageF32 flat(20, 20, 1, 80.0f);
  const ImageF32 patch = Crop(RandomImage(20, 20, 2), 0, 0, 4, 4);
  const ImageF32 ncc = NormalizedCrossCorrelation(flat, patch);
  for (float v : ncc.data) EXPECT_EQ(v, 0.0f);
}

TEST(PatchResponses, AreTheMaxOfAbsoluteNccOverTheMask) {
  const ImageF32 image = RandomImage(48, 40, 3);
  PatchChannels channels{image, RandomImage(48, 40, 4)};
  PatchDictionary dictionary;
  dictionary.window_width = 20;
  dictionary.window_height = 16;
  dictionary.mask_size = 7;
  dictionary.patches.push_back({PatchChannel::kIntensity, Crop(image, 9, 5, 5, 4), 3, 2});
  dictionary.patches.push_back(
      {PatchChannel::kGradient, Crop(channels.gradient, 0, 0, 8, 8), 10, 6});
  const std::vector<ImageF32> responses = PatchResponses(channels, dictionary);
  ASSERT_EQ(responses.size(), 2u);
  ASSERT_EQ(responses[0].width, 29);
  ASSERT_EQ(responses[0].height, 25);
  for (size_t f = 0; f < 2; ++f) {
    const PatchFeature& patch = dictionary.patches[f];
    const ImageF32& source = f == 0 ? channels.intensity : channels.gradient;
    const int max_x = source.width - patch.patch.width, max_y = source.height - patch.patch.height;
    double worst = 0.0;
    for (int y = 0; y < responses[f].height; y += 2) {
      for (int x = 0; x < responses[f].width; x += 3) {
        double best = 0.0;
        for (int dy = -3; dy <= 3; ++dy) {
          for (int dx = -3; dx <= 3; ++dx) {
            const int px = x + patch.offset_x + dx, py = y + patch.offset_y + dy;
            if (px < 0 || py < 0 || px > max_x || py > max_y) continue;
            best = std::max(best, std::abs(LoopNcc(source, patch.patch, px, py)));
          }
        }
        worst = std::max(worst, std::abs(responses[f].at(x, y) - best));
      }
    }
    EXPECT_LT(worst, 1e-4) << "patch " << f;
  }
  // The window whose patch sits where it was cut sees a response of 1.
  EXPECT_NEAR(responses[0].at(9 - 3, 5 - 2), 1.0, 1e-5);
}

TEST(PatchDictionary, ReportsAPatchOutsideTheWindowAndAnEvenMask) {
  PatchDictionary dictionary;
  dictionary.mask_size = 6;
  dictionary.patches.push_back({PatchChannel::kIntensity, ImageF32(8, 8, 1), 30, 0});
  const std::string v = dictionary.Validate();
  EXPECT_THAT(v, ::testing::HasSubstr("PatchDictionary.mask_size = 6: must be odd"));
  EXPECT_THAT(v, ::testing::HasSubstr("PatchDictionary.patches[0]: a 8x8x1 patch at (30, 0)"));
}

}  // namespace
}  // namespace semloc::multimodal
