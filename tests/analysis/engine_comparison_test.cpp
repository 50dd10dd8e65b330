// The comparison tools behind railsim validate.
#include "analysis/engine_comparison.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/frequency_response.h"

namespace railsim {
namespace {

TEST(FitPhasor, RecoversAKnownSinusoidAndIgnoresAnOffset) {
  const double omega = 7.0;
  const std::complex<double> x(0.3, -1.2);
  std::vector<double> t, values;
  for (int k = 0; k < 997; ++k) {
    t.push_back(0.0013 * k);
    values.push_back(std::real(x * std::exp(std::complex<double>(0, omega * t.back()))) + 0.25);
  }
  const std::complex<double> fitted = fitPhasor(t, values, omega);
  EXPECT_NEAR(fitted.real(), x.real(), 1e-12);
  EXPECT_NEAR(fitted.imag(), x.imag(), 1e-12);
}

TEST(HarmonicWheelsetPhasors, MatchTheSineConvention) {
  // z = A sin(2 pi s / L): at s0 = L / 4 the wheelset is at its crest, phasor A.
  const Eigen::VectorXcd z = calcHarmonicWheelsetPhasors({0.0, 1.0}, 4.0, 2e-3);
  EXPECT_NEAR(z(0).real(), 0.0, 1e-18);
  EXPECT_NEAR(z(0).imag(), -2e-3, 1e-18);
  EXPECT_NEAR(z(1).real(), 2e-3, 1e-18);
}

TEST(MatchEigenvalues, PairsNearestAndSkipsLowerHalfPlane) {
  Eigen::VectorXcd a(3), b(3);
  a << std::complex<double>(-1, 5), std::complex<double>(-1, -5), -3.0;
  b << -3.0 + 1e-9, std::complex<double>(-1, -5), std::complex<double>(-1, 5 + 5e-6);
  const std::vector<EigenvalueMatch> m = matchEigenvalues(a, b);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].relative_difference, 5e-6 / std::abs(a(0)), 1e-15);
  EXPECT_NEAR(m[1].relative_difference, 1e-9 / 3.0, 1e-15);  // -3 + 1e-9 is not exact in binary
}

TEST(CompareHistories, RelativeToEachChannelsPeak) {
  TimeHistory a, b;
  a.names = b.names = {"time_s", "x", "zero"};
  a.appendSample({0.0, 2.0, 0.0});
  a.appendSample({1.0, -4.0, 0.0});
  b.appendSample({0.0, 2.0, 0.0});
  b.appendSample({1.0, -4.002, 0.0});
  const std::vector<ChannelDifference> d = compareHistories(a, b);
  ASSERT_EQ(d.size(), 1u);  // the all-zero channel has no peak to compare with
  EXPECT_EQ(d[0].channel, "x");
  EXPECT_NEAR(d[0].relative_difference, 0.002 / 4.0, 1e-15);
  b.names[1] = "y";
  EXPECT_THROW(compareHistories(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace railsim
