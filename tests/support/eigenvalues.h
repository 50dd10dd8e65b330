// Comparing eigenvalue sets of state matrices, for the tests that hold engines and planes
// against each other.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace railsim {
namespace test {

inline std::vector<std::complex<double>> calcEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  return {e.data(), e.data() + e.size()};
}

// The largest distance from an eigenvalue of `a` to its match in `b` (each of `b` used once),
// relative to the eigenvalue's modulus (or 1 for the near-zero ones).
inline double calcEigenvalueMismatch(std::vector<std::complex<double>> a,
                                     std::vector<std::complex<double>> b) {
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size()) return INFINITY;
  double worst = 0.0;
  for (const std::complex<double>& x : a) {
    const auto nearest = std::min_element(
        b.begin(), b.end(), [&](auto p, auto q) { return std::abs(p - x) < std::abs(q - x); });
    worst = std::max(worst, std::abs(*nearest - x) / std::max(std::abs(x), 1.0));
    b.erase(nearest);
  }
  return worst;
}

}  // namespace test
}  // namespace railsim
