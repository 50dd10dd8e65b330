// A registered element law on the Simbody engine (issue 20, item 2): the bump stop beside
// configuration 1's primary_11 pushes with its closed-form force once the bogie closes its
// clearance, its energy enters the stored energy, and on a rough track that closes it the power
// balance of the whole vehicle holds.
#include <gtest/gtest.h>

#include <memory>

#include "model/model_loader.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "support/bump_stop_vehicle.h"
#include "support/energy_balance.h"
#include "track/track_input.h"
#include "track/track_profile.h"
#include "track/wheelset_excitation.h"

namespace railsim {
namespace {

TEST(ElementLawTest, TheBumpStopPushesOnceItsClearanceCloses) {
  const test::BumpStopData b;
  const VehicleDescription v = test::loadConfig1WithStop(b);
  const NoExcitation track;
  const SimbodyVehicle simbody(v, track);
  ASSERT_EQ(simbody.getNumElements(), 7);
  const int bogie = v.findBody("bogie_1"), stop = 6;
  for (double drop : {0.5 * b.clearance_m, b.clearance_m + 1e-3}) {
    SimTK::State state = simbody.getDefaultState();
    simbody.getBounceMobilizer(bogie).setOneQ(state, 0, -drop);
    simbody.getSystem().realize(state, SimTK::Stage::Acceleration);
    const ElementOutput& out = simbody.getElement(stop).getOutput(state);
    EXPECT_NEAR(out.elongation_m, -drop, 1e-15);
    const double p = drop > b.clearance_m ? drop - b.clearance_m : 0.0;
    const double k = b.stiffness_N_per_m, k3 = b.cubic_stiffness_N_per_m3;
    EXPECT_NEAR(out.upper_force_N, k * p + k3 * p * p * p, 1e-9 * k * b.clearance_m) << drop;
    EXPECT_NEAR(simbody.getElement(stop).calcPotentialEnergy(state),
                0.5 * k * p * p + 0.25 * k3 * p * p * p * p, 1e-12 * k * b.clearance_m)
        << drop;
    // The stop's push reaches the bogie: its acceleration differs from the vehicle without it
    // by the stop's force over the bogie's mass (3000 kg).
    const VehicleDescription plain = loadVehicle(test::sourcePath("models/config1.urdf"));
    const SimbodyVehicle without(plain, track);
    SimTK::State other = without.getDefaultState();
    without.getBounceMobilizer(bogie).setOneQ(other, 0, -drop);
    without.getSystem().realize(other, SimTK::Stage::Acceleration);
    EXPECT_NEAR(simbody.getBounceMobilizer(bogie).getOneUDot(state, 0) -
                    without.getBounceMobilizer(bogie).getOneUDot(other, 0),
                out.upper_force_N / 3000.0, 1e-9)
        << drop;
  }
}

// A 2 mm broadband track at 100 km/h closes the 0.5 mm clearance again and again; the work the
// wheelsets put in still equals the stored energy's change (the stop's own included) plus what
// the dampers dissipated, to 1e-6 of the work.
TEST(ElementLawTest, ThePowerBalanceHoldsWithTheStopClosing) {
  test::BumpStopData b;
  b.clearance_m = 5e-4;
  const VehicleDescription v = test::loadConfig1WithStop(b);
  double largest_push = 0.0;
  const test::EnergyBalanceRun run =
      test::runOnBroadbandTrack(v, [&](const SimbodyVehicle& simbody, const SimTK::State& s) {
        largest_push = std::max(largest_push, simbody.getElement(6).getOutput(s).upper_force_N);
      });
  EXPECT_GT(largest_push, 100.0);  // newtons: the stop did close
  EXPECT_GT(run.largest_work_J, 1.0);
  EXPECT_LT(run.worst_imbalance_J, 1e-6 * run.largest_work_J);
}

}  // namespace
}  // namespace railsim
