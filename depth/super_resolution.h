#pragma once

#include <string>
#include <vector>

#include "core/image.h"

namespace semloc::depth {

// Laser depths projected into a camera image: seed 002's set L of measured pixels and their
// depths z. Invariants: pixels and depth_m have one entry each per measurement; every pixel
// index (v * width + u) lies in the image and appears once; depths are finite and > 0.
struct SparseDepth {
  int width = 0;
  int height = 0;
  std::vector<int> pixels;
  std::vector<float> depth_m;

  // Every violated invariant, one per line, or "".
  std::string Validate() const;
};

// Options of the super-resolution MRF (seed 002 eq. 1-3). The paper gives no values; lambda_m,
// k and c were chosen with `semloc sr-eval` on held-out rendered office views (docs/depth.md).
struct MrfOptions {
  double lambda_m = 0.1;  // Huber threshold of both potentials, metres; > 0.
  double k = 3.0;         // weight of the data term against smoothness (eq. 3); > 0.
  // Edge weights w = exp(-c |x_a - x_b|^2) on RGB in [0, 1]; >= 0 (0: smooth everywhere).
  double c = 300.0;
  int max_iterations = 200;  // L-BFGS iterations, >= 1 (the early stop of the paper).
  double tolerance = 3e-4;   // relative gradient norm at which L-BFGS stops; > 0.
  int history = 4;           // L-BFGS correction pairs, >= 1 (docs/depth.md: speed).
  // Where L-BFGS starts when no `initial` depth is given. kFirstOrder (the default): the
  // solution of Diebel-Thrun's first-order energy with these options (SolveDiebelThrun, coarse
  // to fine, cheap to converge), then the MRF at full resolution from it. kLinear: linear
  // interpolation over the Delaunay triangulation of the measurements (InterpolateLinear; the
  // paper interpolates quadratically), coarse to fine. kNearest: the nearest measurement's
  // depth (InterpolateNearest), coarse to fine. With the early stop the result depends on the
  // start; on rendered office views the first-order start is both the fastest and the most
  // accurate (docs/depth.md).
  enum class Start { kLinear, kNearest, kFirstOrder };
  Start start = Start::kFirstOrder;
  // Coarse to fine (without `initial`): the same energy is first minimised on images halved
  // pyramid_levels - 1 times, each result upsampled as the next finer level's start; the
  // coarsest level starts from `start`. Smoothness then spreads across the image in few
  // iterations, which a second-order MRF at full resolution needs thousands for
  // (docs/depth.md). Levels stop halving below 16 pixels; 1 = full resolution only; >= 1.
  // A warm start (`initial`) is solved at full resolution only.
  int pyramid_levels = 3;

  // Every violated constraint, one per line ("MrfOptions.k = 0: must be > 0"), or "".
  std::string Validate() const;
};

// A dense depth image and how it was found.
struct SuperResolutionResult {
  Image<float> depth_m;  // one channel, the image's size.
  int iterations = 0;    // L-BFGS iterations at full resolution.
  // Before the full-resolution solve: at the coarser pyramid levels, or (start kFirstOrder) in
  // the first-order solve and its pyramid, summed.
  int coarse_iterations = 0;
  double objective = 0.0;  // the minimised energy.
  bool converged = false;  // stopped by the tolerance rather than the iteration cap.
  double ms = 0.0;
};

// Every pixel takes the depth of the nearest measured pixel (OpenCV's labelled distance
// transform). Throws InputError if `depth` is invalid or empty.
Image<float> InterpolateNearest(const SparseDepth& depth);

// Seed 002 eq. 1-3: minimises k sum_L h(y - z) + sum_I [w^v h(2 y_ij - y_i,j-1 - y_i,j+1)
// + w^h h(2 y_ij - y_i-1,j - y_i+1,j)] over the depths y of every pixel by L-BFGS (LBFGSpp)
// with the analytic gradient, from `initial` (e.g. the previous frame's result) or, if null,
// options.start's interpolation. Second differences only where both neighbours exist. Throws
// InputError if the options or `depth` are invalid, `rgb` is not the depth's size or `initial` is.
SuperResolutionResult SolveMrf(const ImageRgb8& rgb, const SparseDepth& depth,
                               const MrfOptions& options, const Image<float>* initial = nullptr);

// Diebel and Thrun's first-order MRF with l2 penalties, the model seed 002 compares against:
// k sum_L (y - z)^2 + sum over 4-neighbour pairs w_ab (y_a - y_b)^2, same weights and solver
// (options.lambda_m unused).
SuperResolutionResult SolveDiebelThrun(const ImageRgb8& rgb, const SparseDepth& depth,
                                       const MrfOptions& options,
                                       const Image<float>* initial = nullptr);

}  // namespace semloc::depth
