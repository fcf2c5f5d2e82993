#include "detection/features.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "detection/internal/filters.h"
#include "detection/internal/geometry.h"
#include "detection/reference/random_images.h"
#include "detection/reference/reference_detector.h"

namespace semloc::detection {
namespace {

using ::testing::HasSubstr;

ImageF32 Affine(const ImageF32& image, float a, float b) {
  ImageF32 out = image;
  for (float& v : out.data) v = a * v + b;
  return out;
}

float MaxAbsDifference(const BlockHistograms& x, const BlockHistograms& y) {
  float worst = 0.0f;
  for (size_t i = 0; i < x.values.size(); ++i) {
    worst = std::max(worst, std::abs(x.values[i] - y.values[i]));
  }
  return worst;
}

TEST(Hoge, BlockHistogramsChangeByAtMost1e3UnderAffineIntensityChange) {
  const ImageF32 grey = GreyOf(ToFloatRgb(reference::RandomImage(96, 48, 6, 11), "test"));
  const HogeOptions options;
  for (bool wrap : {false, true}) {
    const BlockHistograms h = ComputeHoge(grey, options, wrap);
    for (auto [a, b] : {std::pair{2.5f, 40.0f}, std::pair{0.3f, -10.0f}, std::pair{1.0f, 100.0f}}) {
      EXPECT_LE(MaxAbsDifference(h, ComputeHoge(Affine(grey, a, b), options, wrap)), 1e-3f)
          << "a = " << a << ", b = " << b << ", wrap = " << wrap;
    }
  }
}

TEST(Hoge, EveryBlockHistogramSumsToOne) {
  const ImageF32 grey = GreyOf(ToFloatRgb(reference::RandomImage(64, 40, 5, 3), "test"));
  const BlockHistograms h = ComputeHoge(grey, HogeOptions{}, true);
  ASSERT_EQ(h.num_bins, 9);
  ASSERT_EQ(h.width_blocks, 16);
  ASSERT_EQ(h.height_blocks, 10);
  for (int by = 0; by < h.height_blocks; ++by) {
    for (int bx = 0; bx < h.width_blocks; ++bx) {
      double sum = 0.0;
      for (int bin = 0; bin < h.num_bins; ++bin) sum += h.at(bx, by, bin);
      EXPECT_NEAR(sum, 1.0, 1e-5) << "block " << bx << ", " << by;
    }
  }
}

TEST(Hoge, FlatImageIsAllNoStructure) {
  const BlockHistograms h = ComputeHoge(ImageF32(16, 16, 1, 77.0f), HogeOptions{}, false);
  for (int by = 0; by < h.height_blocks; ++by) {
    for (int bx = 0; bx < h.width_blocks; ++bx) EXPECT_EQ(h.at(bx, by, 8), 1.0f);
  }
}

TEST(Hoge, VerticalEdgeHasMostEnergyAtOrientationZero) {
  ImageF32 grey(32, 32, 1, 10.0f);
  for (int v = 0; v < 32; ++v)
    for (int u = 16; u < 32; ++u) grey.at(u, v) = 200.0f;
  const BlockHistograms h = ComputeHoge(grey, HogeOptions{}, false);
  // Blocks 3 and 4 straddle the edge at u = 16; orientation 0 is d2/dx2 (across the edge).
  for (int bin = 1; bin < 9; ++bin) EXPECT_GT(h.at(3, 4, 0), h.at(3, 4, bin));
}

TEST(Hoge, MatchesTheReferenceLoops) {
  const ImageF32 grey = GreyOf(ToFloatRgb(reference::RandomImage(60, 36, 4, 5), "test"));
  for (bool wrap : {false, true}) {
    const BlockHistograms fast = ComputeHoge(grey, HogeOptions{}, wrap);
    const reference::Histograms slow = reference::Hoge(grey, HogeOptions{}, wrap);
    ASSERT_EQ(fast.values.size(), slow.values.size());
    for (size_t i = 0; i < fast.values.size(); ++i) {
      ASSERT_NEAR(fast.values[i], slow.values[i], 1e-5) << "value " << i << " wrap " << wrap;
    }
  }
}

TEST(Hoge, MatchesTheReferenceLoopsForEverySigmaKernel) {
  // sigma 0.5 .. 2 px have kernels unrolled per radius (2 .. 6), 2.5 px the general loops; 3 px
  // mirrors more than once at the borders of this 28 x 10 image.
  const ImageF32 grey = GreyOf(ToFloatRgb(reference::RandomImage(28, 10, 3, 6), "test"));
  for (double sigma : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) {
    HogeOptions options;
    options.sigma_px = sigma;
    for (bool wrap : {false, true}) {
      const BlockHistograms fast = ComputeHoge(grey, options, wrap);
      const reference::Histograms slow = reference::Hoge(grey, options, wrap);
      ASSERT_EQ(fast.values.size(), slow.values.size());
      for (size_t i = 0; i < fast.values.size(); ++i) {
        ASSERT_NEAR(fast.values[i], slow.values[i], 1e-5)
            << "sigma " << sigma << " value " << i << " wrap " << wrap;
      }
    }
  }
}

TEST(Hqc, EveryBlockHistogramSumsToOneOver64Colours) {
  const BlockHistograms h = ComputeHqc(ToFloatRgb(reference::RandomImage(40, 24, 3, 8), "t"), {});
  ASSERT_EQ(h.num_bins, 64);
  for (int by = 0; by < h.height_blocks; ++by) {
    for (int bx = 0; bx < h.width_blocks; ++bx) {
      double sum = 0.0;
      for (int bin = 0; bin < 64; ++bin) sum += h.at(bx, by, bin);
      EXPECT_NEAR(sum, 1.0, 1e-6);
    }
  }
}

TEST(Hqc, QuantisesToTheNearestOfFourLevelsPerChannel) {
  ImageF32 rgb(4, 4, 3);
  for (int i = 0; i < 16; ++i) {
    rgb.data[3 * i] = 250.0f;     // -> level 3
    rgb.data[3 * i + 1] = 90.0f;  // -> level 1 (85)
    rgb.data[3 * i + 2] = 40.0f;  // -> level 0
  }
  const BlockHistograms h = ComputeHqc(rgb, {});
  EXPECT_EQ(h.at(0, 0, (3 * 4 + 1) * 4 + 0), 1.0f);
}

TEST(Features, RejectANanPixelNamingIt) {
  ImageF32 grey(16, 16, 1, 1.0f);
  grey.at(5, 7) = std::numeric_limits<float>::quiet_NaN();
  try {
    ComputeHoge(grey, HogeOptions{}, false);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("pixel (5, 7)"));
    EXPECT_THAT(e.what(), HasSubstr("finite"));
  }
  ImageF32 rgb(16, 16, 3, 1.0f);
  rgb.at(2, 3, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(ComputeHqc(rgb, {}), InputError);
}

TEST(Features, RejectAGreyImageForHqcAndAnImageSmallerThanABlock) {
  EXPECT_THROW(ComputeHqc(ImageF32(16, 16, 1), {}), InputError);
  EXPECT_THROW(ComputeHoge(ImageF32(3, 3, 1), HogeOptions{}, false), InputError);
  EXPECT_THROW(ToFloatRgb(ImageRgb8(8, 8, 1), "panorama"), InputError);
  EXPECT_THROW(ToFloatRgb(ImageRgb8(), "panorama"), InputError);
}

TEST(PyramidResize, AveragesOverPixelFootprints) {
  const ImageF32 image = ToFloatRgb(reference::RandomImage(40, 20, 1, 9), "t");
  const ImageF32 small = internal::ResizeArea(image, 30, 15);
  // Plain area average: output pixel (x, y) covers [x, x + 1) * 4/3 in both axes.
  for (int y = 0; y < 15; ++y) {
    for (int x = 0; x < 30; ++x) {
      for (int c = 0; c < 3; ++c) {
        double sum = 0.0, area = 0.0;
        for (int v = 0; v < 20; ++v) {
          const double oy = std::max(
              0.0, std::min(v + 1.0, (y + 1) * 4.0 / 3) - std::max<double>(v, y * 4.0 / 3));
          for (int u = 0; u < 40; ++u) {
            const double ox = std::max(
                0.0, std::min(u + 1.0, (x + 1) * 4.0 / 3) - std::max<double>(u, x * 4.0 / 3));
            sum += ox * oy * image.at(u, v, c);
            area += ox * oy;
          }
        }
        ASSERT_NEAR(small.at(x, y, c), sum / area, 1e-3) << x << ", " << y;
      }
    }
  }
}

TEST(PyramidResize, AveragesOverUnevenFootprintsUpToTheLastPixel) {
  // 41 -> 13 and 23 -> 7: footprints of 3.15 and 3.29 px cover 4 or 5 pixels, the last ones
  // ending exactly at the image's edge.
  const ImageF32 image = ToFloatRgb(reference::RandomImage(41, 23, 1, 10), "t");
  const ImageF32 small = internal::ResizeArea(image, 13, 7);
  const double sx = 41.0 / 13, sy = 23.0 / 7;
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 13; ++x) {
      for (int c = 0; c < 3; ++c) {
        double sum = 0.0, area = 0.0;
        for (int v = 0; v < 23; ++v) {
          const double oy =
              std::max(0.0, std::min(v + 1.0, (y + 1) * sy) - std::max(v * 1.0, y * sy));
          for (int u = 0; u < 41; ++u) {
            const double ox =
                std::max(0.0, std::min(u + 1.0, (x + 1) * sx) - std::max(u * 1.0, x * sx));
            sum += ox * oy * image.at(u, v, c);
            area += ox * oy;
          }
        }
        ASSERT_NEAR(small.at(x, y, c), sum / area, 1e-3) << x << ", " << y;
      }
    }
  }
}

TEST(PyramidResize, EightBitInputGivesTheFloatInputsBits) {
  const ImageRgb8 image = reference::RandomImage(64, 24, 3, 12);
  for (auto [w, h] : {std::pair{48, 18}, std::pair{32, 12}, std::pair{40, 24}, std::pair{83, 31}}) {
    EXPECT_EQ(internal::ResizeArea(image, w, h), internal::ResizeArea(ToFloatRgb(image, "t"), w, h))
        << w << " x " << h;
  }
}

TEST(ColourQuantiser, GivesQuantiseLevelsBitForBitAroundEveryThreshold) {
  for (int k : {2, 3, 4, 7, 16}) {
    const internal::ColourQuantiser quantiser(k);
    for (int step = 0; step <= 255 * 8; ++step) {
      float v = step / 8.0f;
      for (int i = 0; i < 6; ++i) {
        ASSERT_EQ(quantiser.Level(v), internal::QuantiseLevel(v, k)) << "k " << k << " v " << v;
        v = std::nextafter(v, 256.0f);
      }
    }
    for (float v : {-3.0f, -0.0f, 255.5f, 1e6f}) {
      EXPECT_EQ(quantiser.Level(v), internal::QuantiseLevel(v, k)) << v;
    }
    for (int v = 0; v < 256; ++v) {
      ASSERT_EQ(quantiser.Level8(static_cast<std::uint8_t>(v)),
                internal::QuantiseLevel(static_cast<float>(v), k));
    }
  }
}

}  // namespace
}  // namespace semloc::detection
