// Random profiles from the ORE B176 spectra: the synthesized PSD matches the target in every
// octave band of the wavelength range, the variance is the spectrum's integral, seeds repeat.
#include "track/track_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/spectrum.h"

namespace railsim {
namespace {

TEST(TrackSpectrum, OreB176FormulaAndLevels) {
  // At W = Wc the formula is A / (2 (Wc^2 + Wr^2)) * ... evaluate directly:
  const double wc = 0.8246, wr = 0.0206, w = 0.3;
  EXPECT_DOUBLE_EQ(calcTrackPsd(TrackSpectrum::kOreB176Low, w),
                   4.032e-7 * wc * wc / ((w * w + wr * wr) * (w * w + wc * wc)));
  EXPECT_NEAR(
      calcTrackPsd(TrackSpectrum::kOreB176High, w) / calcTrackPsd(TrackSpectrum::kOreB176Low, w),
      1.080e-6 / 4.032e-7, 1e-12);
  EXPECT_EQ(parseTrackSpectrum("ore-b176-high"), TrackSpectrum::kOreB176High);
  EXPECT_THROW(parseTrackSpectrum("ore-b176"), std::invalid_argument);
}

TEST(TrackSpectrum, SynthesizedPsdMatchesTheTargetInEachOctaveBand) {
  ProfileSynthesis options;
  options.length_m = 50000.0;
  options.seed = 42;
  const TabulatedProfile profile = synthesizeTrackProfile(TrackSpectrum::kOreB176Low, options);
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
      target += calcTrackPsd(TrackSpectrum::kOreB176Low, 2 * M_PI * psd.frequency_Hz[k]);
      ++bins;
    }
    ASSERT_GT(bins, 8);
    EXPECT_NEAR(measured / target, 1.0, 0.10) << "octave " << longest / 2 << "-" << longest << " m";
  }
  EXPECT_EQ(bands, 7);
}

TEST(TrackSpectrum, VarianceIsTheIntegralOverTheBandAndSeedsRepeat) {
  ProfileSynthesis options;
  options.length_m = 5000.0;
  const TabulatedProfile a = synthesizeTrackProfile(TrackSpectrum::kOreB176High, options);
  const TabulatedProfile b = synthesizeTrackProfile(TrackSpectrum::kOreB176High, options);
  options.seed = 2;
  const TabulatedProfile c = synthesizeTrackProfile(TrackSpectrum::kOreB176High, options);
  double variance = 0.0, differs = 0.0;
  const long n = std::lround(options.length_m / options.spacing_m);
  for (long k = 0; k < n; ++k) {
    const double s = k * options.spacing_m;
    variance += std::pow(a.calcAt(s).z_m, 2) / n;
    EXPECT_EQ(a.calcAt(s).z_m, b.calcAt(s).z_m);
    differs = std::max(differs, std::abs(a.calcAt(s).z_m - c.calcAt(s).z_m));
  }
  EXPECT_GT(differs, 1e-4);
  // Integral of S over 2 pi / 150 .. 2 pi / 1 rad/m (midpoint rule, fine enough).
  double integral = 0.0;
  const double w0 = 2 * M_PI / 150, w1 = 2 * M_PI, dw = (w1 - w0) / 200000;
  for (double w = w0 + dw / 2; w < w1; w += dw)
    integral += calcTrackPsd(TrackSpectrum::kOreB176High, w) * dw;
  EXPECT_NEAR(variance, integral, 0.03 * integral);  // discrete wave numbers at 2 pi / 5000
}

TEST(TrackSpectrum, SlopeAndCurvatureAreTheProfilesDerivatives) {
  ProfileSynthesis options;
  options.length_m = 2000.0;
  const TabulatedProfile p = synthesizeTrackProfile(TrackSpectrum::kOreB176Low, options);
  const double h = 1e-3;
  for (double s : {10.0, 333.3, 1500.02}) {
    EXPECT_NEAR(p.calcAt(s).slope, (p.calcAt(s + h).z_m - p.calcAt(s - h).z_m) / (2 * h), 1e-8);
    EXPECT_NEAR(p.calcAt(s).curvature_per_m,
                (p.calcAt(s + h).slope - p.calcAt(s - h).slope) / (2 * h), 1e-6);
  }
}

}  // namespace
}  // namespace railsim
