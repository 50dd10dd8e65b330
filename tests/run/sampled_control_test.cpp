// The sampled control loop both engines share: the acceleration estimator's gains (DC, ramp,
// cut-off) and what SampledControl holds per damper (u_R scaled by K_PC, I_R independent of it).
#include "run/sampled_control.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/semi_active_damper.h"
#include "support/controlled_run.h"

namespace railsim {
namespace {

// A constant velocity: the low-pass settles on it (DC gain 1), so the estimate goes to zero and
// its sum, the filtered velocity, to the velocity itself.
TEST(AccelerationEstimator, ConstantVelocityGivesZeroAcceleration) {
  const double T = 1e-3, v = 0.37;
  AccelerationEstimator estimator(100.0, T);
  double filtered = 0.0, last = 0.0;
  for (int k = 0; k < 500; ++k) {
    last = estimator.update(v);
    filtered += last * T;  // the backward differences add up to the filtered velocity
  }
  EXPECT_NEAR(filtered, v, 1e-12 * v);
  EXPECT_LT(std::abs(last), 1e-9 * v / T);
}

// v = a t: after the transient the filtered velocity lags by a constant delay, so its backward
// difference is a exactly (to rounding).
TEST(AccelerationEstimator, VelocityRampGivesItsSlope) {
  for (const double cutoff_Hz : {100.0, 30.0}) {
    const double T = 1e-3, a = -2.5;
    AccelerationEstimator estimator(cutoff_Hz, T);
    double estimate = 0.0;
    for (int k = 0; k < 1000; ++k) estimate = estimator.update(a * k * T);
    EXPECT_NEAR(estimate, a, 1e-9 * std::abs(a)) << cutoff_Hz << " Hz";
  }
}

// A sinusoid at the cut-off: the Butterworth filter (bilinear, prewarped) passes 1/sqrt(2) of it
// exactly, and the backward difference multiplies by |1 - e^{-j w T}| / T = 2 sin(w T / 2) / T.
// The steady-state amplitude is fitted over whole periods.
TEST(AccelerationEstimator, GainAtTheCutoffIsOneOverRootTwo) {
  struct Case {
    double cutoff_Hz, sample_time_s;
  };
  for (const Case c : {Case{100.0, 1e-3}, Case{25.0, 1e-3}, Case{200.0, 5e-4}}) {
    const double w = 2 * M_PI * c.cutoff_Hz, T = c.sample_time_s, V = 0.01;
    const int per_period = static_cast<int>(std::lround(1.0 / (c.cutoff_Hz * T)));
    ASSERT_NEAR(per_period * c.cutoff_Hz * T, 1.0, 1e-12);
    AccelerationEstimator estimator(c.cutoff_Hz, T);
    const int settle = 50 * per_period, fitted = 20 * per_period;
    double sine = 0.0, cosine = 0.0;
    for (int k = 0; k < settle + fitted; ++k) {
      const double t = k * T, estimate = estimator.update(V * std::sin(w * t));
      if (k < settle) continue;
      sine += 2.0 / fitted * estimate * std::sin(w * t);
      cosine += 2.0 / fitted * estimate * std::cos(w * t);
    }
    const double amplitude = std::hypot(sine, cosine);
    const double difference_gain = 2.0 * std::sin(0.5 * w * T) / T;
    EXPECT_NEAR(amplitude / (difference_gain * V), 1.0 / std::sqrt(2.0), 1e-9)
        << c.cutoff_Hz << " Hz at " << T << " s";
  }
}

// The held u_R is K_PC times the plugin's (eq. 4.3.1) value; I_R, from the unscaled request and
// curve, is the same whatever K_PC.
TEST(SampledControl, HoldsKpcTimesThePluginsForceAndAnIndependentCurrent) {
  const VehicleLayout layout = test::loadSemiActiveLayout("models/config1.urdf");
  const VehicleDescription& vehicle = layout.getVehicle();
  SampledControl unit(layout, test::makeControl("skyhook", {}, 1.0), 1e-3);
  SampledControl scaled(layout, test::makeControl("skyhook", {}, 3.0), 1e-3);
  ASSERT_EQ(unit.getNumDampers(), 4);
  EXPECT_EQ(unit.getRequiredForces(), std::vector<double>(4, 0.0));  // before the first sample
  EXPECT_EQ(unit.getRequiredCurrents(), std::vector<double>(4, 0.0));

  const double z_rate = 0.02, pitch_rate = 0.01, rate = 0.03;  // zdot dL' > 0: SkyHook is on
  const std::vector<double> x(layout.getNumCoordinates(), 0.0);
  std::vector<double> rates = x;
  for (size_t b = 0; b < vehicle.bodies.size(); ++b)
    if (vehicle.bodies[b].role == BodyRole::kFree) {
      rates[layout.getBounceIndex(static_cast<int>(b))] = z_rate;
      rates[layout.getPitchIndex(static_cast<int>(b))] = pitch_rate;
    }
  const std::vector<DamperKinematics> dampers(4, {0.0, rate, rate, 0.0});
  unit.sample(0.0, x, rates, dampers);
  scaled.sample(0.0, x, rates, dampers);
  int inside = 0;
  for (int j = 0; j < 4; ++j) {
    const SemiActiveDamper& d = vehicle.semi_active_dampers[layout.getSemiActiveDampers()[j]];
    const double lever_arm = vehicle.elements[d.element].upper.offset_from_com_m[0];
    const double expected = -0.5 * (300000.0 * z_rate + lever_arm * 50000.0 * pitch_rate);
    EXPECT_NEAR(unit.getRequiredForces()[j], expected, 1e-12 * std::abs(expected)) << j;
    EXPECT_DOUBLE_EQ(scaled.getRequiredForces()[j], 3.0 * unit.getRequiredForces()[j]) << j;
    EXPECT_EQ(scaled.getRequiredCurrents()[j], unit.getRequiredCurrents()[j]) << j;
    EXPECT_DOUBLE_EQ(unit.getRequiredCurrents()[j],
                     calcIntermediateCurrent(vehicle.damper_curves[d.curve], expected, rate))
        << j;
    const double current = unit.getRequiredCurrents()[j];
    inside += current > 0.0 && current < 1.0;
  }
  EXPECT_EQ(inside, 4);  // inside the band, where a wrong scaling would show
  EXPECT_EQ(unit.getLastSampleTime(), 0.0);
}

}  // namespace
}  // namespace railsim
