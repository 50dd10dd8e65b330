// The Simbody semi-active damper in a controlled run: the power balance of the vehicle still
// closes with the dampers' dissipation in it.
#include "simbody/suspension_force.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "run/sampled_control.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "support/controlled_run.h"
#include "support/energy_balance.h"

namespace railsim {
namespace {

struct EnergyCase {
  std::string file, controller;
};
void PrintTo(const EnergyCase& c, std::ostream* os) {
  *os << c.file << " " << c.controller;
}

class SemiActiveEnergyBalance : public ::testing::TestWithParam<EnergyCase> {};

// As the passive EnergyBalance tests (simbody_vehicle_test.cpp): the work the wheelsets put in
// equals the change of stored energy plus what was dissipated (now including every semi-active
// damper's -u_F dL' >= 0), at every step end, to 1e-6 of the work; the sampler's events change
// I_R, never the state, so nothing jumps.
TEST_P(SemiActiveEnergyBalance, InputWorkIsStoredPlusDissipated) {
  const VehicleLayout layout = test::loadSemiActiveLayout(GetParam().file);
  const VehicleDescription& v = layout.getVehicle();
  const auto profile =
      std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(55.6, 0.463, 24, 2e-3));
  const ProfileExcitation track(profile, 100 / 3.6, calcWheelsetOffsets(v));
  SampledControl control(layout, test::makeControl(GetParam().controller), 1e-3);
  const SimbodyVehicle simbody(layout, track, &control);
  SimulationOptions options;
  options.duration_s = 1.0;
  options.accuracy = 1e-8;
  test::EnergyBalanceWatch watch(simbody);
  test::SemiActiveDamperWatch dampers(simbody);
  int steps = 0;
  const auto begin = std::chrono::steady_clock::now();
  simulateSimbody(simbody, options, [&](const SimTK::State& s) {
    watch(s);
    dampers(s);
    ++steps;
  });
  const double semi_active = dampers.getDissipated();
  std::printf(
      "  %d step ends in %.2f s; |W - dE - D| <= %.3g J of W up to %.3g J; D = %.3g J, %.3g J of "
      "it in the semi-active dampers\n",
      steps, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(),
      watch.getWorstImbalance(), watch.getLargestWork(), watch.getDissipated(), semi_active);
  EXPECT_GT(steps, 1000);  // at least one per sample
  EXPECT_GT(watch.getLargestWork(), 1.0);
  EXPECT_GT(dampers.getLargestCurrent(), 0.1);  // the controller did switch the dampers on
  EXPECT_TRUE(watch.isDissipationMonotonic());  // every damper dissipates
  // Their share is far above the tolerance, so a balance without them would fail.
  EXPECT_GT(semi_active, 0.01 * watch.getDissipated());
  EXPECT_LT(watch.getWorstImbalance(), 1e-6 * watch.getLargestWork());
}

INSTANTIATE_TEST_SUITE_P(Controllers, SemiActiveEnergyBalance,
                         ::testing::Values(EnergyCase{"models/config1.urdf", "skyhook"},
                                           EnergyCase{"models/config2.urdf", "add"}),
                         [](const auto& info) {
                           return info.param.file.substr(7, 7) + "_" + info.param.controller;
                         });

}  // namespace
}  // namespace railsim
