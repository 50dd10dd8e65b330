// Ride comfort: the weightings against the standards' tabulated values, a sinusoid of known
// amplitude through the frequency-domain weighting, the running RMS and EN 12299's mean comfort
// index and classes.
#include "analysis/ride_comfort.h"

#include <gtest/gtest.h>

#include <cmath>

namespace railsim {
namespace {

// ISO 2631-1:1997 Table 3, Wk at the one-third-octave centre frequencies (factor / 1000). The
// table has three significant digits; ISO 8041 allows +-1 dB (12 %) in the passband, and the
// filter definition here meets the table to its rounding.
TEST(RideComfortTest, WkMeetsIso2631Table3) {
  const struct {
    double f_Hz, factor;
  } table[] = {{0.5, 0.418}, {1.0, 0.482},  {2.0, 0.531},  {4.0, 0.967},
               {8.0, 1.036}, {16.0, 0.768}, {31.5, 0.405}, {63.0, 0.186}};
  for (const auto& row : table)
    EXPECT_NEAR(std::abs(calcWeighting(ComfortWeighting::kWk, row.f_Hz)), row.factor,
                0.6e-3 + 0.002 * row.factor)
        << row.f_Hz << " Hz";
}

// The value each weighting takes at its reference frequency, 100 rad/s (15.915 Hz), as the
// instruments' makers quote them to four digits (ISO 8041): Wb 0.8126, Wd 0.1261.
TEST(RideComfortTest, WbAndWdAtTheReferenceFrequency) {
  const double f = 100.0 / (2 * M_PI);
  EXPECT_NEAR(std::abs(calcWeighting(ComfortWeighting::kWb, f)), 0.8126, 0.6e-4);
  EXPECT_NEAR(std::abs(calcWeighting(ComfortWeighting::kWd, f)), 0.1261, 0.6e-4);
  EXPECT_EQ(calcWeighting(ComfortWeighting::kWb, 0.0), std::complex<double>(0.0));
  // Wb passes the railway band and cuts the quasi-static and the structure-borne ends.
  EXPECT_GT(std::abs(calcWeighting(ComfortWeighting::kWb, 6.0)), 0.95);
  EXPECT_LT(std::abs(calcWeighting(ComfortWeighting::kWb, 0.1)), 0.05);
  EXPECT_LT(std::abs(calcWeighting(ComfortWeighting::kWb, 400.0)), 0.02);
}

// A sinusoid a sin(2 pi f t) of a whole number of periods: away from the record's ends, where
// the filters ring in, the weighted RMS is a |W(f)| / sqrt(2) and the weighted signal is the
// sinusoid scaled by |W| and shifted by arg W.
TEST(RideComfortTest, SinusoidOfKnownAmplitudeGivesItsWeightedRms) {
  const double fs = 1000.0, a = 0.5;
  for (double f : {1.0, 4.0, 12.0}) {
    std::vector<double> signal, time;
    for (int k = 0; k < 60000; ++k) {
      time.push_back(k / fs);
      signal.push_back(a * std::sin(2 * M_PI * f * k / fs));
    }
    const std::vector<double> weighted = applyWeighting(signal, fs, ComfortWeighting::kWb);
    const std::complex<double> w = calcWeighting(ComfortWeighting::kWb, f);
    double sum = 0.0, worst = 0.0;
    for (int k = 10000; k < 50000; ++k) {
      sum += weighted[k] * weighted[k];
      const double expected = a * std::abs(w) * std::sin(2 * M_PI * f * k / fs + std::arg(w));
      worst = std::max(worst, std::abs(weighted[k] - expected));
    }
    EXPECT_NEAR(std::sqrt(sum / 40000), a * std::abs(w) / std::sqrt(2.0), 1e-4 * a) << f;
    EXPECT_LT(worst, 1e-3 * a) << f;
    // The running RMS over 5 s is the same, from the first whole window on.
    const RunningRms running = calcRunningRms(time, weighted);
    ASSERT_EQ(running.rms.size(), 60000u - 5000u + 1u);
    EXPECT_DOUBLE_EQ(running.time_s.front(), 4.999);
    EXPECT_NEAR(running.rms[20000], a * std::abs(w) / std::sqrt(2.0), 1e-4 * a) << f;
  }
}

// Blocks of known RMS: the 95th percentile interpolates between the sorted blocks.
TEST(RideComfortTest, MeanComfortIsSixTimesThe95thPercentileOfTheBlocks) {
  const double fs = 100.0;
  std::vector<double> time, weighted;
  // 2 s of lead, then 20 blocks of 5 s whose RMS is 0.01 k (k = 20, 19, ..., 1), then 3 s left
  // over (not a whole block).
  for (int k = 0; k < 200; ++k) time.push_back(k / fs), weighted.push_back(9.0);
  for (int b = 0; b < 20; ++b)
    for (int k = 0; k < 500; ++k)
      time.push_back(time.size() / fs), weighted.push_back((k % 2 ? 1 : -1) * 0.01 * (20 - b));
  for (int k = 0; k < 300; ++k) time.push_back(time.size() / fs), weighted.push_back(9.0);
  const MeanComfort comfort = calcMeanComfortVertical(time, weighted, 2.0);
  EXPECT_EQ(comfort.blocks, 20);
  // Sorted 0.01 ... 0.20; position 0.95 x 19 = 18.05: 0.19 + 0.05 x 0.01.
  EXPECT_NEAR(comfort.a95_m_s2, 0.1905, 1e-12);
  EXPECT_NEAR(comfort.index, 6 * 0.1905, 1e-12);
  EXPECT_EQ(comfort.comfort_class, "comfortable");
  EXPECT_THROW(calcMeanComfortVertical(time, weighted, 110.0), std::invalid_argument);
}

// The full index (EN 12299 standard method, longitudinal term left out): each direction's 95th
// percentile on its own, then 6 sqrt(a_Y^2 + a_Z^2).
TEST(RideComfortTest, MeanComfortWithTheLateralTermAddsTheSquares) {
  const double fs = 100.0;
  std::vector<double> time, lateral, vertical;
  // 20 blocks of 5 s: vertical block RMS 0.01 k (k = 20 ... 1), lateral 0.02 k in reverse order.
  for (int b = 0; b < 20; ++b)
    for (int k = 0; k < 500; ++k) {
      time.push_back(time.size() / fs);
      vertical.push_back((k % 2 ? 1 : -1) * 0.01 * (20 - b));
      lateral.push_back((k % 2 ? -1 : 1) * 0.02 * (b + 1));
    }
  const MeanComfort comfort = calcMeanComfort(time, lateral, vertical, 0.0);
  EXPECT_EQ(comfort.blocks, 20);
  EXPECT_NEAR(comfort.a95_m_s2, 0.1905, 1e-12);
  EXPECT_NEAR(comfort.a95_lateral_m_s2, 0.381, 1e-12);
  EXPECT_NEAR(comfort.index, 6 * std::sqrt(0.1905 * 0.1905 + 0.381 * 0.381), 1e-12);
  EXPECT_EQ(comfort.comfort_class, "medium");  // 2.556
  // No lateral motion: the vertical part alone.
  const std::vector<double> still(time.size(), 0.0);
  EXPECT_NEAR(calcMeanComfort(time, still, vertical, 0.0).index,
              calcMeanComfortVertical(time, vertical, 0.0).index, 1e-15);
}

TEST(RideComfortTest, ComfortClassesOfEn12299) {
  EXPECT_EQ(getComfortClass(0.99), "very comfortable");
  EXPECT_EQ(getComfortClass(1.0), "comfortable");
  EXPECT_EQ(getComfortClass(2.0), "medium");
  EXPECT_EQ(getComfortClass(3.99), "medium");
  EXPECT_EQ(getComfortClass(4.0), "uncomfortable");
  EXPECT_EQ(getComfortClass(5.0), "very uncomfortable");
}

TEST(RideComfortTest, TooShortASignalIsRefused) {
  EXPECT_THROW(applyWeighting({1.0}, 1000.0, ComfortWeighting::kWb), std::invalid_argument);
  EXPECT_THROW(applyWeighting({1.0, 2.0}, 0.0, ComfortWeighting::kWb), std::invalid_argument);
  EXPECT_EQ(getWeightingName(ComfortWeighting::kWk), "Wk");
}

}  // namespace
}  // namespace railsim
