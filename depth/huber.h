#pragma once

#include <cmath>

namespace semloc::depth {

// Seed 002 footnote 4's Huber penalty: h(x; lambda) = x^2 for |x| <= lambda and
// lambda (2 |x| - lambda) beyond; convex and continuously differentiable. lambda > 0.
inline double Huber(double x, double lambda) {
  const double a = std::abs(x);
  return a <= lambda ? x * x : lambda * (2.0 * a - lambda);
}

// dh/dx: 2 x inside [-lambda, lambda], 2 lambda sign(x) outside.
inline double HuberDerivative(double x, double lambda) {
  if (x > lambda) return 2.0 * lambda;
  if (x < -lambda) return -2.0 * lambda;
  return 2.0 * x;
}

}  // namespace semloc::depth
