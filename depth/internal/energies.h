#pragma once

// The two energies the super-resolution minimises, with analytic gradients; internal so tests
// can check them against finite differences.

#include <Eigen/Core>
#include <vector>

#include "core/image.h"
#include "depth/super_resolution.h"

namespace semloc::depth::internal {

// Seed 002's energy: k sum_L Phi + sum_I Psi (eq. 1-3, the negative log of eq. 3 without the
// partition function).
struct MrfEnergy {
  int width = 0, height = 0;
  double k = 1.0, lambda = 1.0;
  const SparseDepth* measured = nullptr;
  // w of the second difference centred at a pixel along its row (neighbours u +- 1; w^v of
  // eq. 2) and along its column (v +- 1; w^h), 0 at the image border.
  std::vector<double> along_row, along_column;

  // The energy at depths y (row-major pixels), gradient into `gradient`.
  double operator()(const Eigen::VectorXd& y, Eigen::VectorXd& gradient) const;
};

// Diebel and Thrun's first-order l2 energy: k sum_L (y - z)^2 + sum w_ab (y_a - y_b)^2 over
// 4-neighbour pairs.
struct DiebelThrunEnergy {
  int width = 0, height = 0;
  double k = 1.0;
  const SparseDepth* measured = nullptr;
  std::vector<double> right, down;  // w of the pairs (p, p + 1) and (p, p + width).

  double operator()(const Eigen::VectorXd& y, Eigen::VectorXd& gradient) const;
};

// exp(-c |x_a - x_b|^2) between pixels a and b (row-major indices) of RGB scaled to [0, 1].
double EdgeWeight(const ImageRgb8& rgb, int a, int b, double c);

// The energies of `depth` over `rgb` (same size, checked by the caller) with `options`;
// they point at `depth`, which must outlive them.
MrfEnergy MakeMrfEnergy(const ImageRgb8& rgb, const SparseDepth& depth, const MrfOptions& options);
DiebelThrunEnergy MakeDiebelThrunEnergy(const ImageRgb8& rgb, const SparseDepth& depth,
                                        const MrfOptions& options);

}  // namespace semloc::depth::internal
