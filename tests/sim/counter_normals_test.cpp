// The degradations' counter-based normals: the quantile function at known points, the moments
// and the Kolmogorov-Smirnov distance of two million draws, and draws addressed by their key.
#include "sim/internal/counter_normals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace semloc::sim::internal {
namespace {

TEST(CounterNormals, QuantileMatchesTabulatedValues) {
  EXPECT_NEAR(NormalQuantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-10);
  EXPECT_NEAR(NormalQuantile(0.025), -1.959963984540054, 1e-10);
  EXPECT_NEAR(NormalQuantile(1e-6), -4.753424308822899, 1e-9);
}

TEST(CounterNormals, TwoMillionDrawsHaveTheNormalsMomentsAndDistribution) {
  constexpr int n = 2000000;
  std::vector<float> z(n);
  FillCounterNormals(12345, n, z.data());
  double m1 = 0.0, m2 = 0.0, m4 = 0.0;
  for (const float v : z) {
    m1 += v;
    m2 += double(v) * v;
    m4 += double(v) * v * v * v;
  }
  m1 /= n;
  m2 /= n;
  m4 /= n;
  EXPECT_NEAR(m1, 0.0, 5.0 / std::sqrt(double(n)));
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0 / n));  // var(Z^4) = 105 - 9.
  std::sort(z.begin(), z.end());
  double ks = 0.0;
  for (int i = 0; i < n; i += 97) {
    const double cdf = 0.5 * std::erfc(-z[i] / std::sqrt(2.0));
    ks = std::max({ks, std::abs(cdf - double(i) / n), std::abs(cdf - double(i + 1) / n)});
  }
  EXPECT_LT(ks, 1.63 / std::sqrt(double(n)));  // the 99 % point of the KS statistic.
  EXPECT_LT(z.front(), -4.5);                  // the exact tails are reached.
  EXPECT_GT(z.back(), 4.5);
}

TEST(CounterNormals, TheSameKeyGivesTheSameDrawsAndAnotherKeyOthers) {
  std::vector<float> a(1001), b(1001), c(1001), prefix(10);
  FillCounterNormals(7, 1001, a.data());
  FillCounterNormals(7, 1001, b.data());
  FillCounterNormals(8, 1001, c.data());
  FillCounterNormals(7, 10, prefix.data());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_TRUE(std::equal(prefix.begin(), prefix.end(), a.begin()));  // addressed by index.
}

}  // namespace
}  // namespace semloc::sim::internal
