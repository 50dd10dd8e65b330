// Welch PSD, RMS and variation: Parseval, a sine of known amplitude, flat white noise.
#include "analysis/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace railsim {
namespace {

constexpr double kRate_Hz = 1000.0;

std::vector<double> whiteNoise(size_t n, double sigma, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = normal(generator);
  return x;
}

double integrate(const Spectrum& s) {
  double sum = 0.0;
  for (double p : s.psd) sum += p;
  return sum * (s.frequency_Hz[1] - s.frequency_Hz[0]);
}

TEST(WelchPsd, ParsevalIntegralEqualsMeanSquare) {
  for (auto window : {WelchOptions::Window::kHann, WelchOptions::Window::kRectangular}) {
    const std::vector<double> x = whiteNoise(200000, 1.3, 7);
    WelchOptions options;
    options.window = window;
    const double mean_square = std::pow(calcRms(x), 2);
    EXPECT_NEAR(integrate(calcWelchPsd(x, kRate_Hz, options)), mean_square, 0.01 * mean_square);
  }
}

TEST(WelchPsd, SineGivesItsRmsAndAPeakHoldingItsPower) {
  const double amplitude = 0.02, f0 = 125.0;  // 128 cycles per 1024-sample segment: on a bin
  std::vector<double> x(64000);
  for (size_t k = 0; k < x.size(); ++k) x[k] = amplitude * std::sin(2 * M_PI * f0 * k / kRate_Hz);
  EXPECT_NEAR(calcRms(x), amplitude / std::sqrt(2.0), 1e-6 * amplitude);
  const Spectrum s = calcWelchPsd(x, kRate_Hz);
  const size_t peak = findPsdPeak(s);
  EXPECT_DOUBLE_EQ(s.frequency_Hz[peak], f0);
  // The Hann window spreads the line over three bins; together they hold A^2 / 2.
  const double df = s.frequency_Hz[1];
  const double line = (s.psd[peak - 1] + s.psd[peak] + s.psd[peak + 1]) * df;
  EXPECT_NEAR(line, amplitude * amplitude / 2, 0.01 * amplitude * amplitude / 2);
}

TEST(WelchPsd, WhiteNoiseIsFlat) {
  const double sigma = 0.5;
  const Spectrum s = calcWelchPsd(whiteNoise(400000, sigma, 11), kRate_Hz);
  const double level = 2 * sigma * sigma / kRate_Hz;  // one-sided
  // Averaged over bands of 32 bins, within 10 % of the level everywhere but at DC.
  for (size_t first = 1; first + 32 < s.psd.size(); first += 32) {
    double mean = 0.0;
    for (size_t k = first; k < first + 32; ++k) mean += s.psd[k] / 32;
    EXPECT_NEAR(mean, level, 0.1 * level) << "band from " << s.frequency_Hz[first] << " Hz";
  }
}

TEST(WelchPsd, RejectsBadOptions) {
  const std::vector<double> x(100, 1.0);
  WelchOptions options;
  EXPECT_THROW(calcWelchPsd(x, kRate_Hz, options), std::invalid_argument);  // 1024 > 100
  options.segment_length = 50;
  options.overlap = 1.0;
  EXPECT_THROW(calcWelchPsd(x, kRate_Hz, options), std::invalid_argument);
}

TEST(Rms, AfterSettlingAndVariation) {
  const std::vector<double> x = {10, -10, 3, -4, 3, -4};
  EXPECT_DOUBLE_EQ(calcRms(x, 2), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(calcVariationPercent(2.0, 1.5), 25.0);
  EXPECT_THROW(calcRms(x, 6), std::invalid_argument);
}

}  // namespace
}  // namespace railsim
