#pragma once

#include <string>

#include "core/image.h"
#include "depth/super_resolution.h"

namespace semloc::depth {

// The classic upsamplers seed 002's MRF is measured against (docs/depth.md). Each throws
// InputError if `depth` is invalid or `rgb` is not its size.

// Linear interpolation over the Delaunay triangulation of the measured pixels (OpenCV's
// Subdiv2D); pixels outside the triangulation take the nearest measurement.
Image<float> InterpolateLinear(const SparseDepth& depth);

struct FilterOptions {
  // Chosen on held-out rendered office views (docs/depth.md, "Choosing the options").
  int radius_px = 12;           // joint bilateral: window half-width, >= 1.
  double sigma_colour = 10.0;   // joint bilateral: colour sigma on 0-255 RGB, > 0.
  double sigma_space_px = 3.0;  // joint bilateral: spatial sigma, > 0.
  int guided_radius_px = 4;     // guided filter: window half-width, >= 1.
  double guided_eps = 1e-2;     // guided filter: regularisation on [0, 1] RGB, > 0.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// Joint bilateral upsampling as normalised convolution: the filtered measurements divided by
// the filtered measurement mask, both guided by `rgb` (OpenCV ximgproc's jointBilateralFilter);
// pixels no measurement reaches take InterpolateNearest's depth.
Image<float> JointBilateralUpsample(const ImageRgb8& rgb, const SparseDepth& depth,
                                    const FilterOptions& options);

// The guided filter (He et al., OpenCV ximgproc's guidedFilter) applied to InterpolateNearest's
// depth with `rgb` as the guide.
Image<float> GuidedUpsample(const ImageRgb8& rgb, const SparseDepth& depth,
                            const FilterOptions& options);

}  // namespace semloc::depth
