// The Simbody vehicle against the state-space model (same file, same layout): linearized state
// matrices and eigenvalues, element forces and their signs.
#include "simbody/simbody_vehicle.h"

#include <gtest/gtest.h>

#include <complex>

#include "model/model_loader.h"
#include "simbody/simbody_linearization.h"
#include "simbody/simbody_simulator.h"
#include "statespace/state_space_model.h"
#include "support/energy_balance.h"
#include "support/test_paths.h"
#include "track/track_profile.h"
#include "track/wheelset_excitation.h"

namespace railsim {
namespace {

struct Case {
  std::string file;
  int modes;
};

class SimbodyAgainstStateSpace : public ::testing::TestWithParam<Case> {};

// Every eigenvalue of one engine has a partner in the other within 1e-6 relative.
TEST_P(SimbodyAgainstStateSpace, EigenvaluesAgree) {
  LoadOptions options;
  options.bending_modes = GetParam().modes;
  const VehicleDescription v = loadVehicle(test::sourcePath(GetParam().file), options);
  const StateSpaceModel model(v);
  const NoExcitation track;
  const SimbodyVehicle simbody(v, track);
  const Eigen::MatrixXd a_simbody = calcSimbodyStateMatrix(simbody);
  ASSERT_EQ(a_simbody.rows(), model.getA().rows());
  const Eigen::VectorXcd expected = model.getA().eigenvalues();
  const Eigen::VectorXcd actual = a_simbody.eigenvalues();
  for (int i = 0; i < expected.size(); ++i) {
    double nearest = 1e300;
    for (int j = 0; j < actual.size(); ++j)
      nearest = std::min(nearest, std::abs(actual(j) - expected(i)));
    EXPECT_LT(nearest, 1e-6 * std::abs(expected(i))) << "eigenvalue " << expected(i);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Vehicles, SimbodyAgainstStateSpace,
    ::testing::Values(Case{"models/config1.urdf", 1}, Case{"models/config1.urdf", 2},
                      Case{"models/config1.urdf", 4}, Case{"models/config2.urdf", 1},
                      Case{"models/config2.urdf", 2}, Case{"models/config2.urdf", 4}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return info.param.file.substr(7, 7) + "_modes" + std::to_string(info.param.modes);
    });

class SimbodyConfig1 : public ::testing::Test {
 protected:
  SimbodyConfig1()
      : vehicle_(loadVehicle(test::sourcePath("models/config1.urdf"))),
        simbody_(vehicle_, track_),
        state_(simbody_.getDefaultState()) {}
  void realize() { simbody_.getSystem().realize(state_, SimTK::Stage::Acceleration); }
  VehicleDescription vehicle_;
  NoExcitation track_;
  SimbodyVehicle simbody_;
  SimTK::State state_;
};

TEST_F(SimbodyConfig1, EquilibriumHasNoForces) {
  realize();
  for (int e = 0; e < simbody_.getNumElements(); ++e)
    EXPECT_EQ(simbody_.getElement(e).getOutput(state_).upper_force_N, 0.0);
  EXPECT_EQ(state_.getUDot().normRMS(), 0.0);
}

TEST_F(SimbodyConfig1, LiftedBogieStretchesItsPrimariesAndCompressesItsSecondary) {
  const int bogie = vehicle_.findBody("bogie_1");
  simbody_.getBounceMobilizer(bogie).setOneQ(state_, 0, 1e-3);
  realize();
  // primary_11 (index 0): dL = +1 mm, force on the bogie -k dL; secondary_1 (index 4): -1 mm.
  EXPECT_NEAR(simbody_.getElement(0).getOutput(state_).elongation_m, 1e-3, 1e-15);
  EXPECT_NEAR(simbody_.getElement(0).getOutput(state_).upper_force_N, -2.4e6 * 1e-3, 1e-9);
  EXPECT_NEAR(simbody_.getElement(4).getOutput(state_).elongation_m, -1e-3, 1e-15);
  EXPECT_NEAR(simbody_.getElement(4).getOutput(state_).upper_force_N, 5e5 * 1e-3, 1e-9);
  // Net vertical force on the bogie: -2 k_I dz - k_II dz.
  EXPECT_NEAR(simbody_.getBounceMobilizer(bogie).getOneUDot(state_, 0),
              -(2 * 2.4e6 + 5e5) * 1e-3 / 3000.0, 1e-9);
}

TEST_F(SimbodyConfig1, PitchIsNoseUpAndAttachmentsFollowIt) {
  // theta = 1 mrad nose-up: the front primary of bogie 1 (x = +b) stretches by b theta.
  const int bogie = vehicle_.findBody("bogie_1");
  simbody_.getPitchMobilizer(bogie).setOneQ(state_, 0, 1e-3);
  realize();
  EXPECT_NEAR(simbody_.getElement(1).getOutput(state_).elongation_m, 1.25 * std::sin(1e-3), 1e-15);
  EXPECT_NEAR(simbody_.getElement(0).getOutput(state_).elongation_m, -1.25 * std::sin(1e-3), 1e-15);
}

TEST_F(SimbodyConfig1, DampersDissipate) {
  // Any velocity: every element's dissipated power is c dL'^2 >= 0, and the damper force
  // opposes the elongation rate.
  const int carbody = vehicle_.findBody("carbody");
  simbody_.getBounceMobilizer(carbody).setOneU(state_, 0, 0.1);
  simbody_.getPitchMobilizer(carbody).setOneU(state_, 0, -0.02);
  realize();
  for (int e = 4; e < 6; ++e) {
    const ElementOutput& out = simbody_.getElement(e).getOutput(state_);
    EXPECT_NEAR(out.dissipated_power_W, 4e4 * out.elongation_rate_m_s * out.elongation_rate_m_s,
                1e-9);
    EXPECT_GT(out.dissipated_power_W, 0.0);
    EXPECT_LT(out.upper_force_N * out.elongation_rate_m_s, 0.0);
  }
}

}  // namespace
}  // namespace railsim

namespace railsim {
namespace {

// Work put in by the wheelsets equals the change of stored energy plus what the dampers
// dissipated, at every step end, to 1e-6 of the work.
void expectEnergyBalance(const std::string& file) {
  int steps = 0;
  const test::EnergyBalanceRun run =
      test::runOnBroadbandTrack(loadVehicle(test::sourcePath(file)),
                                [&](const SimbodyVehicle&, const SimTK::State&) { ++steps; });
  EXPECT_GT(steps, 100);
  EXPECT_GT(run.largest_work_J, 1.0);  // joules: the track really did work
  EXPECT_LT(run.worst_imbalance_J, 1e-6 * run.largest_work_J);
}

TEST(EnergyBalance, Config1) {
  expectEnergyBalance("models/config1.urdf");
}
TEST(EnergyBalance, Config2) {
  expectEnergyBalance("models/config2.urdf");
}

}  // namespace
}  // namespace railsim
