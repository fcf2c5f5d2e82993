#include "depth/super_resolution.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "depth/baselines.h"
#include "depth/huber.h"
#include "depth/internal/energies.h"

namespace semloc::depth {
namespace {

using ::testing::HasSubstr;

TEST(Huber, IsFootnoteFoursPenalty) {
  const double lambda = 0.2;
  EXPECT_DOUBLE_EQ(Huber(0.1, lambda), 0.01);
  EXPECT_DOUBLE_EQ(Huber(-0.2, lambda), 0.04);
  EXPECT_DOUBLE_EQ(Huber(0.5, lambda), 0.2 * (2.0 * 0.5 - 0.2));
  EXPECT_DOUBLE_EQ(Huber(-1.0, lambda), 0.2 * (2.0 - 0.2));
  // Continuous with a continuous derivative at +-lambda.
  EXPECT_NEAR(Huber(lambda + 1e-9, lambda), Huber(lambda - 1e-9, lambda), 1e-8);
  EXPECT_NEAR(HuberDerivative(lambda + 1e-9, lambda), HuberDerivative(lambda - 1e-9, lambda), 1e-8);
  EXPECT_DOUBLE_EQ(HuberDerivative(3.0, lambda), 0.4);
  EXPECT_DOUBLE_EQ(HuberDerivative(-3.0, lambda), -0.4);
}

// A random image, depths on every third pixel, and random depths y.
struct SmallProblem {
  ImageRgb8 rgb{9, 7, 3};
  SparseDepth depth;
  Eigen::VectorXd y;
  explicit SmallProblem(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_real_distribution<double> metres(1.0, 3.0);
    for (auto& value : rgb.data) value = static_cast<std::uint8_t>(byte(rng));
    depth.width = rgb.width;
    depth.height = rgb.height;
    for (int p = 0; p < rgb.width * rgb.height; p += 3) {
      depth.pixels.push_back(p);
      depth.depth_m.push_back(static_cast<float>(metres(rng)));
    }
    y.resize(rgb.width * rgb.height);
    for (int i = 0; i < y.size(); ++i) y[i] = metres(rng);
  }
};

template <typename Energy>
double WorstGradientError(const Energy& energy, const Eigen::VectorXd& y) {
  Eigen::VectorXd gradient, unused;
  energy(y, gradient);
  double worst = 0.0;
  for (int i = 0; i < y.size(); ++i) {
    Eigen::VectorXd plus = y, minus = y;
    const double h = 1e-6;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (energy(plus, unused) - energy(minus, unused)) / (2.0 * h);
    worst = std::max(worst, std::abs(numeric - gradient[i]) / std::max(1.0, std::abs(numeric)));
  }
  return worst;
}

TEST(MrfEnergy, GradientMatchesFiniteDifferences) {
  const SmallProblem problem(7);
  MrfOptions options;
  options.lambda_m = 0.3;  // both sides of the Huber kink occur with depths 1-3 m apart.
  const auto energy = internal::MakeMrfEnergy(problem.rgb, problem.depth, options);
  EXPECT_LT(WorstGradientError(energy, problem.y), 1e-6);
}

TEST(DiebelThrunEnergy, GradientMatchesFiniteDifferences) {
  const SmallProblem problem(8);
  const auto energy = internal::MakeDiebelThrunEnergy(problem.rgb, problem.depth, MrfOptions{});
  EXPECT_LT(WorstGradientError(energy, problem.y), 1e-6);
}

// Two slanted planes meeting at a colour edge, measured on every 5th row and column.
struct SlantedPlanes {
  static constexpr int kWidth = 60, kHeight = 40;
  ImageRgb8 rgb{kWidth, kHeight, 3};
  Image<float> truth{kWidth, kHeight, 1};
  SparseDepth depth;
  SlantedPlanes() {
    depth.width = kWidth;
    depth.height = kHeight;
    for (int v = 0; v < kHeight; ++v) {
      for (int u = 0; u < kWidth; ++u) {
        const bool left = u < 30;
        truth.at(u, v) = left ? 2.0f + 0.04f * u : 4.5f - 0.03f * u + 0.02f * v;
        for (int c = 0; c < 3; ++c) rgb.at(u, v, c) = left ? 60 : 200;
        if (u % 5 == 2 && v % 5 == 2) {
          depth.pixels.push_back(v * kWidth + u);
          depth.depth_m.push_back(truth.at(u, v));
        }
      }
    }
  }
  double Rmse(const Image<float>& estimate) const {
    double sum = 0.0;
    for (size_t i = 0; i < truth.data.size(); ++i) {
      sum += std::pow(estimate.data[i] - truth.data[i], 2);
    }
    return std::sqrt(sum / truth.data.size());
  }
};

TEST(SolveMrf, RecoversSlantedPlanesThatDiebelThrunBends) {
  const SlantedPlanes scene;
  MrfOptions options;
  options.max_iterations = 2000;
  options.tolerance = 1e-7;
  const SuperResolutionResult mrf = SolveMrf(scene.rgb, scene.depth, options);
  const SuperResolutionResult dt = SolveDiebelThrun(scene.rgb, scene.depth, options);
  const double initial = scene.Rmse(InterpolateNearest(scene.depth));
  EXPECT_LT(scene.Rmse(mrf.depth_m), 0.01) << "initial " << initial;
  EXPECT_LT(scene.Rmse(mrf.depth_m), 0.5 * scene.Rmse(dt.depth_m));
  EXPECT_LT(scene.Rmse(mrf.depth_m), 0.25 * initial);
}

TEST(Baselines, LinearInterpolationIsExactOnOnePlane) {
  SparseDepth depth;
  depth.width = 30;
  depth.height = 20;
  const auto plane = [](int u, int v) { return 2.0f + 0.05f * u - 0.02f * v; };
  for (int v = 1; v < 20; v += 6) {
    for (int u = 1; u < 30; u += 7) {
      depth.pixels.push_back(v * 30 + u);
      depth.depth_m.push_back(plane(u, v));
    }
  }
  const Image<float> out = InterpolateLinear(depth);
  // Inside the samples' hull: pixels (1..29, 1..19).
  double worst = 0.0;
  for (int v = 1; v <= 19; ++v) {
    for (int u = 1; u <= 29; ++u)
      worst = std::max(worst, double{std::abs(out.at(u, v) - plane(u, v))});
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(Baselines, TheMrfBeatsEveryBaselineOnSlantedPlanes) {
  const SlantedPlanes scene;
  MrfOptions options;
  options.max_iterations = 2000;
  options.tolerance = 1e-7;
  const double mrf = scene.Rmse(SolveMrf(scene.rgb, scene.depth, options).depth_m);
  const FilterOptions filters;
  const double nearest = scene.Rmse(InterpolateNearest(scene.depth));
  const double linear = scene.Rmse(InterpolateLinear(scene.depth));
  const double bilateral = scene.Rmse(JointBilateralUpsample(scene.rgb, scene.depth, filters));
  const double guided = scene.Rmse(GuidedUpsample(scene.rgb, scene.depth, filters));
  // Straight across the edge linear interpolation and the guided filter's local linear model
  // both smear; only the MRF's second-order term keeps each plane's slope.
  EXPECT_LT(mrf, nearest);
  EXPECT_LT(mrf, linear);
  EXPECT_LT(mrf, bilateral);
  EXPECT_LT(mrf, guided);
}

TEST(SolveMrf, StartsFromAGivenDepthAndStopsAtTheIterationCap) {
  const SlantedPlanes scene;
  MrfOptions options;
  options.max_iterations = 3;
  const SuperResolutionResult warm = SolveMrf(scene.rgb, scene.depth, options, &scene.truth);
  EXPECT_LT(scene.Rmse(warm.depth_m), 0.005);
  EXPECT_LE(warm.iterations, 3);
}

TEST(SolveMrf, CoarseToFineReachesALowerEnergyInTheSameIterations) {
  // Two slanted planes as above at 320 x 200, measured on every 15th row and column: at full
  // resolution alone, smoothness spreads too slowly across the gaps in 60 iterations.
  const int width = 320, height = 200;
  ImageRgb8 rgb(width, height, 3);
  Image<float> truth(width, height, 1);
  SparseDepth depth{width, height, {}, {}};
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const bool left = u < width / 2;
      const double x = u / 100.0, y = v / 100.0;
      truth.at(u, v) = static_cast<float>(left ? 2.0 + 0.4 * x : 4.0 - 0.3 * x + 0.2 * y);
      for (int c = 0; c < 3; ++c) rgb.at(u, v, c) = left ? 60 : 200;
      if (u % 15 == 7 && v % 15 == 7) {
        depth.pixels.push_back(v * width + u);
        depth.depth_m.push_back(truth.at(u, v));
      }
    }
  }
  const auto rmse = [&](const Image<float>& estimate) {
    double sum = 0.0;
    for (size_t i = 0; i < truth.data.size(); ++i) {
      sum += std::pow(estimate.data[i] - truth.data[i], 2);
    }
    return std::sqrt(sum / truth.data.size());
  };
  MrfOptions options;
  options.max_iterations = 60;
  options.tolerance = 1e-9;
  options.start = MrfOptions::Start::kNearest;
  options.pyramid_levels = 1;
  const SuperResolutionResult single = SolveMrf(rgb, depth, options);
  options.pyramid_levels = 3;
  const SuperResolutionResult pyramid = SolveMrf(rgb, depth, options);
  EXPECT_GT(pyramid.coarse_iterations, 0);
  EXPECT_EQ(single.coarse_iterations, 0);
  EXPECT_LT(pyramid.objective, single.objective);
  EXPECT_LT(rmse(pyramid.depth_m), 0.5 * rmse(single.depth_m))
      << rmse(pyramid.depth_m) << " vs " << rmse(single.depth_m);
}

TEST(InterpolateNearest, TakesTheNearestMeasurement) {
  SparseDepth depth;
  depth.width = 10;
  depth.height = 4;
  depth.pixels = {0, 9 + 3 * 10};
  depth.depth_m = {1.0f, 5.0f};
  const Image<float> out = InterpolateNearest(depth);
  EXPECT_EQ(out.at(1, 0), 1.0f);
  EXPECT_EQ(out.at(8, 3), 5.0f);
  EXPECT_EQ(out.at(9, 3), 5.0f);
}

TEST(SuperResolutionInput, ReportsEveryBadOptionAndMeasurement) {
  MrfOptions options;
  options.k = 0.0;
  options.lambda_m = -1.0;
  options.pyramid_levels = 0;
  SparseDepth depth;
  depth.width = 4;
  depth.height = 4;
  depth.pixels = {3, 99};
  depth.depth_m = {1.0f, 2.0f};
  const ImageRgb8 rgb(4, 4, 3);
  try {
    SolveMrf(rgb, depth, options);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("MrfOptions.k = 0: must be > 0"));
    EXPECT_THAT(e.what(), HasSubstr("MrfOptions.lambda_m = -1: must be > 0 (metres)"));
    EXPECT_THAT(e.what(), HasSubstr("MrfOptions.pyramid_levels = 0: must be >= 1"));
    EXPECT_THAT(e.what(), HasSubstr("SparseDepth.pixels[1] = 99: must be a pixel of the image"));
  }
}

TEST(SuperResolutionInput, RefusesAnImageOfAnotherSize) {
  const SlantedPlanes scene;
  const ImageRgb8 small(10, 10, 3);
  EXPECT_THROW(SolveMrf(small, scene.depth, MrfOptions{}), InputError);
}

}  // namespace
}  // namespace semloc::depth
