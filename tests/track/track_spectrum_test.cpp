// Random profiles from the ORE B176 and FRA spectra: the synthesized PSD matches the target in
// every octave band of the wavelength range, the variance is the spectrum's integral, seeds repeat.
#include "track/track_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/spectrum.h"

namespace railsim {
namespace {

const TrackSpectrum& oreLow() {
  return findTrackSpectrum("ore-b176-low");
}
const TrackSpectrum& oreHigh() {
  return findTrackSpectrum("ore-b176-high");
}

TEST(TrackSpectrum, OreB176FormulaAndLevels) {
  const double wc = 0.8246, wr = 0.0206, w = 0.3;
  EXPECT_DOUBLE_EQ(calcTrackPsd(oreLow(), w),
                   4.032e-7 * wc * wc / ((w * w + wr * wr) * (w * w + wc * wc)));
  EXPECT_NEAR(calcTrackPsd(oreHigh(), w) / calcTrackPsd(oreLow(), w), 1.080e-6 / 4.032e-7, 1e-12);
}

TEST(TrackSpectrum, FraClassesFormulaUnitsAndOrder) {
  // S = k Av Wc^2 / (W^2 (W^2 + Wc^2)) with Av in cm^2 rad/m, S in cm^2/(rad/m), k = 0.25.
  const double wc = 0.8245, w = 0.3, k = 0.25, av_class4_cm2 = 0.5376;
  const double s_cm2 = k * av_class4_cm2 * wc * wc / (w * w * (w * w + wc * wc));
  EXPECT_NEAR(calcTrackPsd(findTrackSpectrum("fra-class-4"), w), s_cm2 * 1e-4, 1e-18);
  // Better classes are smoother at every wave number; class 6 lies between the ORE levels at
  // short wavelengths, where both families fall as A Wc^2 / W^4.
  for (int c = 1; c < 6; ++c)
    EXPECT_GT(calcTrackPsd(findTrackSpectrum("fra-class-" + std::to_string(c)), w),
              calcTrackPsd(findTrackSpectrum("fra-class-" + std::to_string(c + 1)), w));
  const double w_short = 2 * M_PI / 1.0;
  const double fra6 = calcTrackPsd(findTrackSpectrum("fra-class-6"), w_short);
  EXPECT_GT(fra6, calcTrackPsd(oreLow(), w_short));
  EXPECT_LT(fra6, calcTrackPsd(oreHigh(), w_short));
}

TEST(TrackSpectrum, NamesAreListedAndUnknownNamesRejected) {
  EXPECT_EQ(getTrackSpectra().size(), 8u);
  EXPECT_EQ(findTrackSpectrum("fra-class-1").name, "fra-class-1");
  EXPECT_EQ(listTrackSpectra().find("ore-b176-low, ore-b176-high, fra-class-1"), 0u);
  try {
    findTrackSpectrum("fra-class-7");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"fra-class-7\" (expected one of ore-b176-low"),
              std::string::npos)
        << e.what();
  }
}

class SynthesizedPsd : public ::testing::TestWithParam<std::string> {};

TEST_P(SynthesizedPsd, MatchesTheTargetInEachOctaveBand) {
  const TrackSpectrum& spectrum = findTrackSpectrum(GetParam());
  ProfileSynthesis options;
  options.length_m = 50000.0;
  options.seed = 42;
  const TabulatedProfile profile = synthesizeTrackProfile(spectrum, options);
  const long n = std::lround(options.length_m / options.spacing_m);
  std::vector<double> z(n);
  for (long k = 0; k < n; ++k) z[k] = profile.calcAt(k * options.spacing_m).z_m;

  WelchOptions welch;
  welch.segment_length = 32768;  // 1638 m: 11 bins in the longest octave
  const Spectrum psd = calcWelchPsd(z, 1.0 / options.spacing_m, welch);  // per cycle/m
  int bands = 0;
  for (double longest = 150.0; longest / 2 >= 1.0; longest /= 2, ++bands) {
    double measured = 0.0, target = 0.0;
    int bins = 0;
    for (size_t k = 1; k < psd.psd.size(); ++k) {
      const double wavelength = 1.0 / psd.frequency_Hz[k];
      if (wavelength > longest || wavelength <= longest / 2) continue;
      measured += psd.psd[k] / (2 * M_PI);  // m^2/(cycle/m) to m^2/(rad/m)
      target += calcTrackPsd(spectrum, 2 * M_PI * psd.frequency_Hz[k]);
      ++bins;
    }
    ASSERT_GT(bins, 8);
    EXPECT_NEAR(measured / target, 1.0, 0.10) << "octave " << longest / 2 << "-" << longest << " m";
  }
  EXPECT_EQ(bands, 7);
}

INSTANTIATE_TEST_SUITE_P(TrackSpectrum, SynthesizedPsd,
                         // The other levels and classes scale these two shapes by a constant.
                         ::testing::Values("ore-b176-low", "fra-class-6"), [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(TrackSpectrum, VarianceIsTheIntegralOverTheBandAndSeedsRepeat) {
  ProfileSynthesis options;
  options.length_m = 5000.0;
  const TabulatedProfile a = synthesizeTrackProfile(oreHigh(), options);
  const TabulatedProfile b = synthesizeTrackProfile(oreHigh(), options);
  options.seed = 2;
  const TabulatedProfile c = synthesizeTrackProfile(oreHigh(), options);
  double variance = 0.0, differs = 0.0;
  const long n = std::lround(options.length_m / options.spacing_m);
  for (long k = 0; k < n; ++k) {
    const double s = k * options.spacing_m;
    variance += std::pow(a.calcAt(s).z_m, 2) / n;
    EXPECT_EQ(a.calcAt(s).z_m, b.calcAt(s).z_m);
    differs = std::max(differs, std::abs(a.calcAt(s).z_m - c.calcAt(s).z_m));
  }
  EXPECT_GT(differs, 1e-4);
  EXPECT_NEAR(variance, calcTrackVariance(oreHigh(), 1.0, 150.0),
              0.03 * variance);  // discrete wave numbers at 2 pi / 5000
}

TEST(TrackSpectrum, VarianceInClosedFormIsTheIntegralOfThePsd) {
  for (const TrackSpectrum& spectrum : getTrackSpectra()) {
    // Midpoint rule over 2 pi / 150 .. 2 pi / 2 rad/m.
    double integral = 0.0;
    const int n = 200000;
    const double w0 = 2 * M_PI / 150, dw = (M_PI - w0) / n;
    for (int i = 0; i < n; ++i) integral += calcTrackPsd(spectrum, w0 + (i + 0.5) * dw) * dw;
    EXPECT_NEAR(calcTrackVariance(spectrum, 2.0, 150.0), integral, 1e-7 * integral)
        << spectrum.name;
  }
  EXPECT_THROW(calcTrackVariance(oreLow(), 5.0, 1.0), std::invalid_argument);
  EXPECT_THROW(calcTrackVariance(oreLow(), 0.0, 1.0), std::invalid_argument);
}

TEST(TrackSpectrum, RandomTrackRepeatsWithItsPeriod) {
  ProfileSynthesis options;
  options.length_m = 2000.0;
  const TabulatedProfile table = synthesizeTrackProfile(oreLow(), options);
  const std::shared_ptr<const TrackProfile> track = makeRandomTrack(oreLow(), options);
  for (double s : {0.0, 123.45, 1999.9}) {
    EXPECT_EQ(track->calcAt(s).z_m, table.calcAt(s).z_m);
    EXPECT_NEAR(track->calcAt(s + 2000.0).z_m, table.calcAt(s).z_m, 1e-15);
    EXPECT_NEAR(track->calcAt(s + 6000.0).slope, table.calcAt(s).slope, 1e-12);
  }
  EXPECT_GT(std::abs(track->calcAt(2500.0).z_m - table.calcAt(2500.0).z_m), 1e-9);  // not held
}

TEST(TrackSpectrum, SlopeAndCurvatureAreTheProfilesDerivatives) {
  ProfileSynthesis options;
  options.length_m = 2000.0;
  const TabulatedProfile p = synthesizeTrackProfile(oreLow(), options);
  const double h = 1e-3;
  for (double s : {10.0, 333.3, 1500.02}) {
    EXPECT_NEAR(p.calcAt(s).slope, (p.calcAt(s + h).z_m - p.calcAt(s - h).z_m) / (2 * h), 1e-8);
    EXPECT_NEAR(p.calcAt(s).curvature_per_m,
                (p.calcAt(s + h).slope - p.calcAt(s - h).slope) / (2 * h), 1e-6);
  }
}

}  // namespace
}  // namespace railsim
