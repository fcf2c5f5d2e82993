#include "depth/super_resolution.h"

#include <LBFGS.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/opencv_bridge.h"
#include "core/validation.h"
#include "depth/baselines.h"
#include "depth/internal/energies.h"

namespace semloc::depth {
namespace {

using Vector = Eigen::VectorXd;

void CheckInputs(const ImageRgb8& rgb, const SparseDepth& depth, const MrfOptions& options,
                 const Image<float>* initial) {
  ThrowIfInvalid(options.Validate() + depth.Validate());
  if (rgb.width != depth.width || rgb.height != depth.height || rgb.channels != 3) {
    throw InputError("super-resolution: image is " + std::to_string(rgb.width) + "x" +
                     std::to_string(rgb.height) + "x" + std::to_string(rgb.channels) +
                     "; expected RGB of the depth's " + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height));
  }
  if (initial != nullptr && (initial->width != depth.width || initial->height != depth.height ||
                             initial->channels != 1)) {
    throw InputError("super-resolution: the initial depth is " + std::to_string(initial->width) +
                     "x" + std::to_string(initial->height) + "; expected " +
                     std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                     ", one channel");
  }
}

template <typename Energy>
SuperResolutionResult Minimise(const Energy& energy, const SparseDepth& depth,
                               const MrfOptions& options, const Image<float>* initial) {
  const auto start = std::chrono::steady_clock::now();
  // kFirstOrder's own first-order solve starts from linear interpolation too.
  const Image<float> first = initial != nullptr ? *initial
                             : options.start == MrfOptions::Start::kNearest
                                 ? InterpolateNearest(depth)
                                 : InterpolateLinear(depth);
  Vector y(static_cast<Eigen::Index>(first.data.size()));
  for (size_t i = 0; i < first.data.size(); ++i) y[i] = first.data[i];
  LBFGSpp::LBFGSParam<double> param;
  param.m = options.history;
  param.epsilon = 1e-10;
  param.epsilon_rel = options.tolerance;
  param.max_iterations = options.max_iterations;
  LBFGSpp::LBFGSSolver<double> solver(param);
  SuperResolutionResult result;
  double fx = 0.0;
  auto f = [&energy](const Vector& x, Vector& g) { return energy(x, g); };
  try {
    result.iterations = solver.minimize(f, y, fx);
    result.converged = result.iterations < options.max_iterations;
  } catch (const std::runtime_error&) {
    // The line search could not improve further: y holds the last accepted iterate, at the
    // limit of double precision for this energy.
    Vector g;
    fx = energy(y, g);
    result.iterations = options.max_iterations;
    result.converged = true;
  }
  result.objective = fx;
  result.depth_m = Image<float>(depth.width, depth.height, 1);
  for (size_t i = 0; i < result.depth_m.data.size(); ++i) {
    result.depth_m.data[i] = static_cast<float>(y[i]);
  }
  result.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// The image and measurements at half resolution: coarse pixel (U, V) covers fine pixels
// (2U..2U+1, 2V..2V+1); where several measurements fall into one, the nearest is kept (as
// registration does).
std::pair<ImageRgb8, SparseDepth> Halve(const ImageRgb8& rgb, const SparseDepth& depth) {
  const int width = (depth.width + 1) / 2, height = (depth.height + 1) / 2;
  ImageRgb8 coarse_rgb(width, height, 3);
  // An odd side is padded by repeating its last row or column, so the halving is exactly 2 x 2
  // blocks, aligned with the measurements' (u / 2, v / 2).
  cv::Mat even;
  cv::copyMakeBorder(cv_bridge::AsMat(rgb), even, 0, 2 * height - depth.height, 0,
                     2 * width - depth.width, cv::BORDER_REPLICATE);
  cv::Mat coarse = cv_bridge::AsMat(coarse_rgb);
  cv::resize(even, coarse, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  std::vector<float> nearest(static_cast<size_t>(width) * height, 0.0f);
  for (size_t m = 0; m < depth.pixels.size(); ++m) {
    const int u = depth.pixels[m] % depth.width, v = depth.pixels[m] / depth.width;
    float& d = nearest[static_cast<size_t>(v / 2) * width + u / 2];
    if (d == 0.0f || depth.depth_m[m] < d) d = depth.depth_m[m];
  }
  SparseDepth coarse_depth{width, height, {}, {}};
  for (size_t p = 0; p < nearest.size(); ++p) {
    if (nearest[p] > 0.0f) {
      coarse_depth.pixels.push_back(static_cast<int>(p));
      coarse_depth.depth_m.push_back(nearest[p]);
    }
  }
  return {std::move(coarse_rgb), std::move(coarse_depth)};
}

// Minimise at `levels` pyramid levels, coarsest first (MrfOptions::pyramid_levels).
template <typename MakeEnergy>
SuperResolutionResult SolvePyramid(const ImageRgb8& rgb, const SparseDepth& depth,
                                   const MrfOptions& options, const Image<float>* initial,
                                   int levels, const MakeEnergy& make_energy) {
  if (initial != nullptr || levels <= 1 || depth.width < 32 || depth.height < 32) {
    return Minimise(make_energy(rgb, depth, options), depth, options, initial);
  }
  const auto start = std::chrono::steady_clock::now();
  const auto [coarse_rgb, coarse_depth] = Halve(rgb, depth);
  const SuperResolutionResult coarse =
      SolvePyramid(coarse_rgb, coarse_depth, options, nullptr, levels - 1, make_energy);
  // Exactly twice the coarse size, then the fine image's part: the inverse of Halve's blocks.
  cv::Mat doubled;
  cv::resize(cv_bridge::AsMat(coarse.depth_m), doubled,
             cv::Size(2 * coarse.depth_m.width, 2 * coarse.depth_m.height), 0, 0, cv::INTER_LINEAR);
  Image<float> upsampled(depth.width, depth.height, 1);
  cv::Mat fine = cv_bridge::AsMat(upsampled);
  doubled(cv::Rect(0, 0, depth.width, depth.height)).copyTo(fine);
  SuperResolutionResult result =
      Minimise(make_energy(rgb, depth, options), depth, options, &upsampled);
  result.coarse_iterations = coarse.iterations + coarse.coarse_iterations;
  result.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

std::string SparseDepth::Validate() const {
  std::string v;
  const std::string p = "SparseDepth";
  RequireFinite(v, width >= 3 && height >= 3, p, "width", width, "and height >= 3 (pixels)");
  if (pixels.size() != depth_m.size()) {
    v += p + ": " + std::to_string(pixels.size()) + " pixels but " +
         std::to_string(depth_m.size()) + " depths; must be one each\n";
  }
  if (pixels.empty()) v += p + ".pixels: empty: must hold at least one measurement\n";
  std::set<int> seen;
  for (size_t m = 0; m < pixels.size(); ++m) {
    if (pixels[m] < 0 || pixels[m] >= width * height || !seen.insert(pixels[m]).second) {
      v += p + ".pixels[" + std::to_string(m) + "] = " + std::to_string(pixels[m]) +
           ": must be a pixel of the image, once\n";
      break;
    }
    if (m < depth_m.size() && !(std::isfinite(depth_m[m]) && depth_m[m] > 0.0f)) {
      v += p + ".depth_m[" + std::to_string(m) + "] = " + FormatViolationValue(depth_m[m]) +
           ": must be finite and > 0 (metres)\n";
      break;
    }
  }
  return v;
}

std::string MrfOptions::Validate() const {
  std::string v;
  const std::string p = "MrfOptions";
  RequireFinite(v, lambda_m > 0.0, p, "lambda_m", lambda_m, "> 0 (metres)");
  RequireFinite(v, k > 0.0, p, "k", k, "> 0");
  RequireFinite(v, c >= 0.0, p, "c", c, ">= 0");
  RequireFinite(v, max_iterations >= 1, p, "max_iterations", max_iterations, ">= 1");
  RequireFinite(v, tolerance > 0.0, p, "tolerance", tolerance, "> 0");
  RequireFinite(v, history >= 1, p, "history", history, ">= 1");
  RequireFinite(v, pyramid_levels >= 1, p, "pyramid_levels", pyramid_levels, ">= 1");
  return v;
}

Image<float> InterpolateNearest(const SparseDepth& depth) {
  ThrowIfInvalid(depth.Validate());
  // distanceTransform measures to the nearest zero pixel: zeros at the measurements.
  cv::Mat free(depth.height, depth.width, CV_8U, cv::Scalar(1));
  for (int p : depth.pixels) free.at<std::uint8_t>(p / depth.width, p % depth.width) = 0;
  cv::Mat distance, labels;
  cv::distanceTransform(free, distance, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Labels number the zero pixels 1.. in row-major order.
  std::vector<std::pair<int, float>> sorted;
  for (size_t m = 0; m < depth.pixels.size(); ++m)
    sorted.push_back({depth.pixels[m], depth.depth_m[m]});
  std::sort(sorted.begin(), sorted.end());
  Image<float> out(depth.width, depth.height, 1);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      out.at(u, v) = sorted[labels.at<int>(v, u) - 1].second;
    }
  }
  return out;
}

SuperResolutionResult SolveMrf(const ImageRgb8& rgb, const SparseDepth& depth,
                               const MrfOptions& options, const Image<float>* initial) {
  CheckInputs(rgb, depth, options, initial);
  const auto make_energy = [](const ImageRgb8& x, const SparseDepth& z, const MrfOptions& o) {
    return internal::MakeMrfEnergy(x, z, o);
  };
  if (initial == nullptr && options.start == MrfOptions::Start::kFirstOrder) {
    const auto start = std::chrono::steady_clock::now();
    MrfOptions first_order = options;
    first_order.start = MrfOptions::Start::kLinear;
    const SuperResolutionResult dt = SolveDiebelThrun(rgb, depth, first_order);
    SuperResolutionResult result = SolvePyramid(rgb, depth, options, &dt.depth_m, 1, make_energy);
    result.coarse_iterations = dt.iterations + dt.coarse_iterations;
    result.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  return SolvePyramid(rgb, depth, options, initial, options.pyramid_levels, make_energy);
}

SuperResolutionResult SolveDiebelThrun(const ImageRgb8& rgb, const SparseDepth& depth,
                                       const MrfOptions& options, const Image<float>* initial) {
  CheckInputs(rgb, depth, options, initial);
  return SolvePyramid(rgb, depth, options, initial, options.pyramid_levels,
                      [](const ImageRgb8& x, const SparseDepth& z, const MrfOptions& o) {
                        return internal::MakeDiebelThrunEnergy(x, z, o);
                      });
}

}  // namespace semloc::depth
