// Free-free beam modes against thesis Tables 3.1 and 3.2 and against the beam's own analytic
// properties (orthogonality, modal mass lambda L).
#include "model/free_free_beam.h"

#include <gtest/gtest.h>

#include <cmath>

namespace railsim {
namespace {

// Thesis data set [29]: L = 20 m, lambda = 600 kg/m, EJ = 2e8 N m^2.
constexpr double kLength = 20.0, kDensity = 600.0, kStiffness = 2e8;

TEST(FreeFreeBeam, RootsSatisfyTheCharacteristicEquation) {
  for (int i = 1; i <= 10; ++i) {
    const double x = calcFreeFreeRoot(i);
    EXPECT_NEAR(std::cos(x) - 1.0 / std::cosh(x), 0.0, 1e-12) << "mode " << i;
    EXPECT_GT(x, i * M_PI);
    EXPECT_LT(x, (i + 1) * M_PI);
  }
  EXPECT_THROW(calcFreeFreeRoot(0), std::invalid_argument);
}

TEST(FreeFreeBeam, Table31RootsAndFrequencies) {
  // The printed fourth root 14.437 is a typo: its own omega_4 = 288.472 needs 14.137.
  const double gamma_L[] = {4.730, 7.853, 10.996, 14.137, 17.279, 20.420};
  const double omega[] = {32.293, 89.017, 174.509, 288.472, 430.928, 601.874};
  const double frequency_Hz[] = {5.140, 14.168, 27.774, 45.912, 68.584, 95.791};
  for (int i = 0; i < 6; ++i) {
    const double root = calcFreeFreeRoot(i + 1);
    EXPECT_NEAR(root, gamma_L[i], 5e-4) << "mode " << i + 1;
    const double w = calcFreeFreeAngularFrequency(root, kLength, kDensity, kStiffness);
    EXPECT_NEAR(w, omega[i], 5e-4) << "mode " << i + 1;
    EXPECT_NEAR(w / (2 * M_PI), frequency_Hz[i], 5e-4) << "mode " << i + 1;
  }
}

TEST(FreeFreeBeam, Table32ShapesAtTheSupports) {
  // Supports at x_R = 3 m and x_F = 17 m.
  const double phi_rear[] = {0.624, -0.235, -0.883, -1.255, -1.300, -1.029};
  for (int i = 0; i < 6; ++i) {
    const double root = calcFreeFreeRoot(i + 1);
    const double sign = (i % 2 == 0) ? 1.0 : -1.0;  // odd modes symmetric, even antisymmetric
    EXPECT_NEAR(calcFreeFreeModeShape(root, 3.0 / kLength), phi_rear[i], 5e-4) << i + 1;
    EXPECT_NEAR(calcFreeFreeModeShape(root, 17.0 / kLength), sign * phi_rear[i], 5e-4) << i + 1;
  }
}

TEST(FreeFreeBeam, EndsOfTheBeamHaveUnitShapeOfAlternatingSign) {
  // Phi(0) = 2 for every mode of this normalisation, and Phi(L) = 2 (-1)^(i+1).
  for (int i = 1; i <= 10; ++i) {
    const double root = calcFreeFreeRoot(i);
    EXPECT_NEAR(calcFreeFreeModeShape(root, 0.0), 2.0, 1e-9);
    EXPECT_NEAR(calcFreeFreeModeShape(root, 1.0), (i % 2 == 1 ? 2.0 : -2.0), 1e-6) << i;
  }
}

TEST(FreeFreeBeam, ModalMassEqualsTheBeamMass) {
  for (int i = 1; i <= 6; ++i)
    EXPECT_NEAR(calcFreeFreeModalMass(calcFreeFreeRoot(i), kLength, kDensity), kDensity * kLength,
                1e-8 * kDensity * kLength)
        << "mode " << i;
}

TEST(FreeFreeBeam, ModesAreOrthogonal) {
  const int n = 4000;
  for (int i = 1; i <= 6; ++i)
    for (int j = i + 1; j <= 6; ++j) {
      double sum = 0.0;
      for (int k = 0; k <= n; ++k) {
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        sum += w * calcFreeFreeModeShape(calcFreeFreeRoot(i), double(k) / n) *
               calcFreeFreeModeShape(calcFreeFreeRoot(j), double(k) / n);
      }
      EXPECT_NEAR(sum / (3.0 * n), 0.0, 1e-9) << i << "," << j;
    }
}

}  // namespace
}  // namespace railsim
