#include "depth/internal/energies.h"

#include <cmath>

#include "depth/huber.h"

namespace semloc::depth::internal {

double EdgeWeight(const ImageRgb8& rgb, int a, int b, double c) {
  double d2 = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    const double d = (rgb.data[3 * a + ch] - rgb.data[3 * b + ch]) / 255.0;
    d2 += d * d;
  }
  return std::exp(-c * d2);
}

double MrfEnergy::operator()(const Eigen::VectorXd& y, Eigen::VectorXd& gradient) const {
  gradient.setZero(y.size());
  double energy = 0.0;
  for (size_t m = 0; m < measured->pixels.size(); ++m) {
    const int p = measured->pixels[m];
    const double r = y[p] - measured->depth_m[m];
    energy += k * Huber(r, lambda);
    gradient[p] += k * HuberDerivative(r, lambda);
  }
  const auto second = [&](int p, int step, double weight) {
    const double s = 2.0 * y[p] - y[p - step] - y[p + step];
    energy += weight * Huber(s, lambda);
    const double d = weight * HuberDerivative(s, lambda);
    gradient[p] += 2.0 * d;
    gradient[p - step] -= d;
    gradient[p + step] -= d;
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 1; u + 1 < width; ++u) second(v * width + u, 1, along_row[v * width + u]);
  }
  for (int v = 1; v + 1 < height; ++v) {
    for (int u = 0; u < width; ++u) second(v * width + u, width, along_column[v * width + u]);
  }
  return energy;
}

double DiebelThrunEnergy::operator()(const Eigen::VectorXd& y, Eigen::VectorXd& gradient) const {
  gradient.setZero(y.size());
  double energy = 0.0;
  for (size_t m = 0; m < measured->pixels.size(); ++m) {
    const int p = measured->pixels[m];
    const double r = y[p] - measured->depth_m[m];
    energy += k * r * r;
    gradient[p] += 2.0 * k * r;
  }
  const auto pair = [&](int a, int b, double weight) {
    const double d = y[a] - y[b];
    energy += weight * d * d;
    gradient[a] += 2.0 * weight * d;
    gradient[b] -= 2.0 * weight * d;
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const int p = v * width + u;
      if (u + 1 < width) pair(p, p + 1, right[p]);
      if (v + 1 < height) pair(p, p + width, down[p]);
    }
  }
  return energy;
}

MrfEnergy MakeMrfEnergy(const ImageRgb8& rgb, const SparseDepth& depth, const MrfOptions& options) {
  MrfEnergy energy;
  energy.width = depth.width;
  energy.height = depth.height;
  energy.k = options.k;
  energy.lambda = options.lambda_m;
  energy.measured = &depth;
  const int n = depth.width * depth.height;
  energy.along_row.assign(n, 0.0);
  energy.along_column.assign(n, 0.0);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const int p = v * depth.width + u;
      if (u > 0 && u + 1 < depth.width) {
        energy.along_row[p] = EdgeWeight(rgb, p - 1, p + 1, options.c);
      }
      if (v > 0 && v + 1 < depth.height) {
        energy.along_column[p] = EdgeWeight(rgb, p - depth.width, p + depth.width, options.c);
      }
    }
  }
  return energy;
}

DiebelThrunEnergy MakeDiebelThrunEnergy(const ImageRgb8& rgb, const SparseDepth& depth,
                                        const MrfOptions& options) {
  DiebelThrunEnergy energy;
  energy.width = depth.width;
  energy.height = depth.height;
  energy.k = options.k;
  energy.measured = &depth;
  const int n = depth.width * depth.height;
  energy.right.assign(n, 0.0);
  energy.down.assign(n, 0.0);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const int p = v * depth.width + u;
      if (u + 1 < depth.width) energy.right[p] = EdgeWeight(rgb, p, p + 1, options.c);
      if (v + 1 < depth.height) energy.down[p] = EdgeWeight(rgb, p, p + depth.width, options.c);
    }
  }
  return energy;
}

}  // namespace semloc::depth::internal
