// Track profiles and the wheelset excitation: derivatives, delays, the smoothed step.
#include "track/track_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/model_loader.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

// dz/ds and d2z/ds2 against central differences of the profile itself.
void expectConsistentDerivatives(const TrackProfile& profile, double s, double tolerance) {
  const double h = 1e-4;
  const ProfilePoint p = profile.calcAt(s), plus = profile.calcAt(s + h),
                     minus = profile.calcAt(s - h);
  EXPECT_NEAR(p.slope, (plus.z_m - minus.z_m) / (2 * h), tolerance) << "at " << s;
  EXPECT_NEAR(p.curvature_per_m, (plus.slope - minus.slope) / (2 * h), tolerance) << "at " << s;
}

TEST(TrackProfile, HarmonicValuesAndDerivatives) {
  const HarmonicProfile profile(4.0, 2e-3);
  EXPECT_NEAR(profile.calcAt(1.0).z_m, 2e-3, 1e-15);  // a quarter wavelength
  EXPECT_NEAR(profile.calcAt(0.0).slope, 2e-3 * 2 * M_PI / 4.0, 1e-15);
  for (double s : {0.3, 1.7, 3.9}) expectConsistentDerivatives(profile, s, 1e-9);
}

TEST(TrackProfile, StepRisesSmoothlyToItsHeight) {
  const StepProfile step(0.01, 1.0, 5.0);
  EXPECT_LT(std::abs(step.calcAt(2.0).z_m), 1e-20);
  EXPECT_NEAR(step.calcAt(5.5).z_m, 0.005, 1e-15);  // half way at the middle of the ramp
  EXPECT_NEAR(step.calcAt(5.0).z_m, 0.01 * 0.5 * (1 - std::erf(1.0)), 1e-15);  // 8 %
  EXPECT_NEAR(step.calcAt(9.0).z_m, 0.01, 1e-15);
  for (double s : {4.8, 5.3, 5.5, 6.1}) expectConsistentDerivatives(step, s, 1e-8);
}

TEST(TrackProfile, SumOfSinesAddsItsComponents) {
  const SumOfSinesProfile sines({{2.0, 1e-3, 0.0}, {0.5, 1e-4, 1.0}});
  const double s = 0.37;
  EXPECT_NEAR(sines.calcAt(s).z_m, 1e-3 * std::sin(M_PI * s) + 1e-4 * std::sin(4 * M_PI * s + 1.0),
              1e-16);
  expectConsistentDerivatives(sines, s, 1e-8);
}

TEST(TrackProfile, PeriodicRepeatsItsSourceBothWays) {
  const auto source = std::make_shared<StepProfile>(0.01, 1.0, 5.0);  // not periodic itself
  const PeriodicProfile periodic(source, 2.0, 10.0);
  for (double s : {2.0, 5.6, 11.9}) {
    EXPECT_EQ(periodic.calcAt(s).z_m, source->calcAt(s).z_m) << s;  // one period from the start
    for (double shifted : {s + 10.0, s + 1000.0, s - 10.0, s - 30.0}) {
      EXPECT_NEAR(periodic.calcAt(shifted).z_m, source->calcAt(s).z_m, 1e-15) << shifted;
      EXPECT_NEAR(periodic.calcAt(shifted).slope, source->calcAt(s).slope, 1e-12) << shifted;
    }
  }
  EXPECT_THROW(PeriodicProfile(source, 0.0, -1.0), std::invalid_argument);
}

TEST(TrackProfile, FadeInIsLevelThenSmoothThenTheSource) {
  const auto source = std::make_shared<HarmonicProfile>(4.0, 2e-3);
  const FadeInProfile fade(source, 10.3, 8.0);  // the source is far from 0 at both ends
  for (double s : {-5.0, 10.29, 10.3}) {
    EXPECT_EQ(fade.calcAt(s).z_m, 0.0);
    EXPECT_EQ(fade.calcAt(s).slope, 0.0);
    EXPECT_EQ(fade.calcAt(s).curvature_per_m, 0.0);
  }
  // Half way, w = 1/2: half the source's height there.
  EXPECT_NEAR(fade.calcAt(14.3).z_m, 0.5 * source->calcAt(14.3).z_m, 1e-16);
  for (double s : {18.3, 18.8, 30.0}) {
    EXPECT_EQ(fade.calcAt(s).z_m, source->calcAt(s).z_m);
    EXPECT_EQ(fade.calcAt(s).curvature_per_m, source->calcAt(s).curvature_per_m);
  }
  // z, z', z'' continuous at both ends: just inside the fade they approach level track at the
  // start and the source at the end.
  const ProfilePoint after_start = fade.calcAt(10.3 + 1e-7);
  const ProfilePoint end = source->calcAt(18.3 - 1e-7), before_end = fade.calcAt(18.3 - 1e-7);
  EXPECT_NEAR(after_start.z_m, 0.0, 1e-20);
  EXPECT_NEAR(after_start.slope, 0.0, 1e-15);
  EXPECT_NEAR(after_start.curvature_per_m, 0.0, 1e-9);
  EXPECT_NEAR(before_end.z_m, end.z_m, 1e-18);
  EXPECT_NEAR(before_end.slope, end.slope, 1e-15);
  EXPECT_NEAR(before_end.curvature_per_m, end.curvature_per_m, 1e-9);
  for (double s : {10.8, 13.6, 18.0}) expectConsistentDerivatives(fade, s, 1e-8);
  EXPECT_THROW(FadeInProfile(source, 0.0, 0.0), std::invalid_argument);
}

TEST(WheelsetExcitation, OffsetsAreTheWheelbases) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config1.urdf"));
  const std::vector<double> p = calcWheelsetOffsets(v);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0], 0.0);   // rear wheelset
  EXPECT_DOUBLE_EQ(p[1], 2.5);   // 2b
  EXPECT_DOUBLE_EQ(p[2], 19.0);  // 2a
  EXPECT_DOUBLE_EQ(p[3], 21.5);  // 2(a + b)
}

TEST(WheelsetExcitation, EachWheelsetSeesTheProfileDelayedByItsOffset) {
  const auto profile = std::make_shared<StepProfile>(0.01, 1.0, 10.0);
  const double v = 20.0;
  const ProfileExcitation track(profile, v, {0.0, 2.5, 19.0, 21.5});
  // The rear wheelset is where the front one was (21.5 m behind it) 21.5 / v seconds later.
  for (double t : {0.1, 0.4, 0.55}) {
    const WheelsetMotion front = track.calcMotion(3, t), rear = track.calcMotion(0, t + 21.5 / v);
    EXPECT_NEAR(rear.z_m, front.z_m, 1e-15);
    EXPECT_NEAR(rear.zdot_m_s, front.zdot_m_s, 1e-12);
    EXPECT_NEAR(front.zdot_m_s, v * profile->calcAt(track.getStartPositions()[3] + v * t).slope,
                1e-12);
  }
}

}  // namespace
}  // namespace railsim

namespace railsim {
namespace {

TEST(TrackProfile, TabulatedReproducesItsSourceAndIsExactAtNodes) {
  const SumOfSinesProfile source = SumOfSinesProfile::makeBroadband(55.6, 0.463, 24, 2e-3);
  const TabulatedProfile table(source, -10.0, 100.0, 0.02);
  for (double s : {-10.0, 0.0, 3.14, 17.071, 55.555, 99.99}) {
    const ProfilePoint a = source.calcAt(s), b = table.calcAt(s);
    EXPECT_NEAR(b.z_m, a.z_m, 1e-9) << s;  // of a 2 mm profile
    EXPECT_NEAR(b.slope, a.slope, 1e-7) << s;
    EXPECT_NEAR(b.curvature_per_m, a.curvature_per_m, 1e-4) << s;  // curvatures ~0.4 1/m
  }
  EXPECT_NEAR(table.calcAt(0.4).z_m, source.calcAt(0.4).z_m, 1e-17);  // a node
  EXPECT_EQ(table.calcAt(500.0).slope, 0.0);                          // held beyond the grid
}

}  // namespace
}  // namespace railsim
