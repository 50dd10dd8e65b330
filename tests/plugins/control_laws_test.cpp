// The built-in control laws, each loaded from its built plugin as railsim loads it, against the
// sign table of its switching condition and the analytic value of its force.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "run/controller.h"
#include "support/controller_sample.h"

namespace railsim {
namespace {

constexpr double kGainZ = 300000.0, kGainPitch = 50000.0;  // thesis section 4.3 defaults

class ControlLaws : public ::testing::Test {
 protected:
  void use(const std::string& law, const std::map<std::string, double>& parameters = {}) {
    plugin_ = ControllerPlugin::load(law, RAILSIM_PLUGIN_DIR);
    controller_ = plugin_->create(plugin_->resolveParameters(parameters), 2,
                                  static_cast<int>(sample_.dampers.size()));
  }

  // u_R of the rear and front dampers for the sample as set up now.
  std::vector<double> compute() {
    std::vector<double> forces;
    controller_->calcRequiredForces(sample_.get(), forces);
    return forces;
  }
  double computeRear() { return compute()[test::ControllerSampleBuilder::kRear]; }

  // The bogie moving at `z_rate`, both dampers extending at `elongation_rate`.
  void setBounce(double z_rate, double elongation_rate) {
    sample_.bogie().z_rate_m_s = z_rate;
    for (RailsimDamperSample& damper : sample_.dampers) {
      damper.upper_rate_m_s = z_rate;
      damper.elongation_rate_m_s = elongation_rate;
    }
  }
  void setBounceAcceleration(double z_acc, double elongation_rate) {
    sample_.bogie().z_acc_m_s2 = z_acc;
    for (RailsimDamperSample& damper : sample_.dampers) {
      damper.upper_acc_m_s2 = z_acc;
      damper.elongation_rate_m_s = elongation_rate;
    }
  }

  // create() refuses `parameters` with a message containing `part`.
  void expectRefused(const std::string& law, const std::map<std::string, double>& parameters,
                     const std::string& part) {
    const auto plugin = ControllerPlugin::load(law, RAILSIM_PLUGIN_DIR);
    try {
      plugin->create(plugin->resolveParameters(parameters), 2, 2);
      ADD_FAILURE() << law << " accepted a bad parameter, expected \"" << part << "\"";
    } catch (const ControllerSetupError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }

  test::ControllerSampleBuilder sample_;
  std::shared_ptr<const ControllerPlugin> plugin_;
  std::unique_ptr<Controller> controller_;
};

TEST_F(ControlLaws, EveryLawLoadsAndNamesItsSource) {
  const std::map<std::string, std::string> sources = {
      {"skyhook", "eq. 4.3.1"},        {"add", "eq. 4.4.1"},
      {"linear_skyhook", "SH-linear"}, {"pdd", "Morselli and Zanasi"},
      {"groundhook", "Savaresi"},      {"sh_add", "Savaresi and Spelta"}};
  for (const auto& [law, source] : sources) {
    const auto plugin = ControllerPlugin::load(law, RAILSIM_PLUGIN_DIR);
    EXPECT_EQ(plugin->getName(), law);
    EXPECT_NE(plugin->getDescription().find(source), std::string::npos)
        << law << ": " << plugin->getDescription();
  }
}

// Thesis Table 4.1: active where zdot_B and dL' have the same sign, with the force pushing the
// bogie against its motion; zero where the signs differ (a damper cannot push that way).
TEST_F(ControlLaws, SkyHookFollowsTable41) {
  use("skyhook");
  sample_.bodies[test::ControllerSampleBuilder::kCarbody].z_rate_m_s = 7.0;  // must not matter
  setBounce(0.1, 0.05);
  EXPECT_DOUBLE_EQ(computeRear(), -0.5 * kGainZ * 0.1);  // pushes down
  setBounce(-0.1, -0.05);
  EXPECT_DOUBLE_EQ(computeRear(), 0.5 * kGainZ * 0.1);  // pushes up
  setBounce(0.1, -0.05);
  EXPECT_EQ(computeRear(), 0.0);
  setBounce(-0.1, 0.05);
  EXPECT_EQ(computeRear(), 0.0);
}

TEST_F(ControlLaws, SkyHookGivesNothingOnTheBoundary) {
  use("skyhook");
  setBounce(0.0, 0.05);
  EXPECT_EQ(computeRear(), 0.0);
  setBounce(0.1, 0.0);
  EXPECT_EQ(computeRear(), 0.0);
}

// The thesis's +-b: the pitch term enters with the damper's signed lever arm.
TEST_F(ControlLaws, SkyHookPitchTermHasTheLeverArmSign) {
  use("skyhook");
  setBounce(0.1, 0.05);
  sample_.bogie().pitch_rate_rad_s = 0.02;
  const double b = test::ControllerSampleBuilder::kLeverArm_m;
  const std::vector<double> forces = compute();
  EXPECT_DOUBLE_EQ(forces[0], -0.5 * (kGainZ * 0.1 - b * kGainPitch * 0.02));  // rear, -b
  EXPECT_DOUBLE_EQ(forces[1], -0.5 * (kGainZ * 0.1 + b * kGainPitch * 0.02));  // front, +b
}

TEST_F(ControlLaws, SkyHookScalesWithItsGains) {
  use("skyhook", {{"gain_z", 600000.0}, {"gain_pitch", 0.0}});
  setBounce(0.1, 0.05);
  sample_.bogie().pitch_rate_rad_s = 0.02;
  const std::vector<double> forces = compute();
  EXPECT_DOUBLE_EQ(forces[0], -0.5 * 600000.0 * 0.1);
  EXPECT_DOUBLE_EQ(forces[1], -0.5 * 600000.0 * 0.1);
}

// reference = 1 tests the damper's upper end instead of the bogie's centre: the bogie rises and
// pitches nose-down, so that its rear point rises faster and its front point sinks.
TEST_F(ControlLaws, SkyHookReferenceOneTestsTheUpperEnd) {
  const double b = test::ControllerSampleBuilder::kLeverArm_m, pitch_rate = -0.12;
  setBounce(0.1, 0.05);
  sample_.bogie().pitch_rate_rad_s = pitch_rate;
  sample_.rear().upper_rate_m_s = 0.1 - b * pitch_rate;   // 0.25 m/s
  sample_.front().upper_rate_m_s = 0.1 + b * pitch_rate;  // -0.05 m/s
  const double front_force = -0.5 * (kGainZ * 0.1 + b * kGainPitch * pitch_rate);
  use("skyhook");
  EXPECT_DOUBLE_EQ(compute()[1], front_force);
  use("skyhook", {{"reference", 1.0}});
  const std::vector<double> forces = compute();
  EXPECT_DOUBLE_EQ(forces[0], -0.5 * (kGainZ * 0.1 - b * kGainPitch * pitch_rate));
  EXPECT_EQ(forces[1], 0.0);
}

// Dampers left and right (issue 20): four on the bogie at (+-b, +-s) share its force, 1/n = 1/4
// each, and add the roll term of their side: each asks half of what the thesis's centre damper
// asked where the bogie does not roll.
TEST_F(ControlLaws, SkyHookSharesTheBogieAmongItsDampersAndAddsRoll) {
  const double b = test::ControllerSampleBuilder::kLeverArm_m, s = 1.0;
  sample_.dampers.resize(4, sample_.dampers[0]);
  const double lever[4] = {-b, -b, b, b}, side[4] = {s, -s, s, -s};
  for (int j = 0; j < 4; ++j) {
    sample_.dampers[j].lever_arm_m = lever[j];
    sample_.dampers[j].lateral_offset_m = side[j];
    sample_.dampers[j].num_sharing = 4;
  }
  setBounce(0.1, 0.05);
  sample_.bogie().pitch_rate_rad_s = 0.02;
  use("skyhook", {{"gain_roll", 0.0}});
  for (int j = 0; j < 4; ++j)
    EXPECT_DOUBLE_EQ(compute()[j], -0.25 * (kGainZ * 0.1 + lever[j] * kGainPitch * 0.02)) << j;
  sample_.bogie().roll_rate_rad_s = 0.03;
  use("skyhook", {{"gain_roll", 70000.0}});
  const std::vector<double> forces = compute();
  for (int j = 0; j < 4; ++j)
    EXPECT_DOUBLE_EQ(
        forces[j], -0.25 * (kGainZ * 0.1 + lever[j] * kGainPitch * 0.02 + side[j] * 70000.0 * 0.03))
        << j;
}

// A lateral damper (a secondary lateral damper on the carbody at -+a) is the sky-hook across the
// track: -1/n (G_y ydot_B + x G_psi psidot_B), switched on ydot_B dL' > 0 (reference 0) or on its
// upper end's lateral velocity (reference 1).
TEST_F(ControlLaws, HookLawsDriveALateralDamperAcrossTheTrack) {
  const double a = 9.5;
  for (int j = 0; j < 2; ++j) {
    RailsimDamperSample& d = sample_.dampers[j];
    d.direction = RAILSIM_DIRECTION_LATERAL;
    d.body = test::ControllerSampleBuilder::kCarbody;
    d.lever_arm_m = j == 0 ? -a : a;
    d.elongation_rate_m_s = 0.02;
  }
  RailsimBodySample& carbody = sample_.bodies[test::ControllerSampleBuilder::kCarbody];
  carbody.y_rate_m_s = 0.04;
  carbody.yaw_rate_rad_s = 0.001;
  carbody.z_rate_m_s = -5.0;  // a vertical law would switch off and ask another force
  sample_.dampers[0].upper_rate_m_s = 0.04 - a * 0.001;
  sample_.dampers[1].upper_rate_m_s = -0.01;  // its end moves the other way
  use("skyhook", {{"gain_lateral", 80000.0}, {"gain_yaw", 20000.0}});
  std::vector<double> forces = compute();
  EXPECT_DOUBLE_EQ(forces[0], -0.5 * (80000.0 * 0.04 - a * 20000.0 * 0.001));
  EXPECT_DOUBLE_EQ(forces[1], -0.5 * (80000.0 * 0.04 + a * 20000.0 * 0.001));
  use("skyhook", {{"gain_lateral", 80000.0}, {"gain_yaw", 20000.0}, {"reference", 1.0}});
  forces = compute();
  EXPECT_DOUBLE_EQ(forces[0], -0.5 * (80000.0 * 0.04 - a * 20000.0 * 0.001));
  EXPECT_EQ(forces[1], 0.0);
  carbody.y_rate_m_s = -0.04;  // ydot_B dL' < 0: off
  use("skyhook");
  EXPECT_EQ(compute()[0], 0.0);
}

TEST_F(ControlLaws, HookLawsRefuseBadParameters) {
  for (const std::string law : {"skyhook", "add", "sh_add"}) {
    expectRefused(law, {{"reference", 2.0}}, "reference must be 0");
    expectRefused(law, {{"gain_z", -1.0}}, "gain_z must be finite and not negative, got -1");
    expectRefused(law, {{"gain_pitch", -1.0}}, "gain_pitch");
    expectRefused(law, {{"gain_roll", -1.0}}, "gain_roll");
    expectRefused(law, {{"gain_lateral", -1.0}}, "gain_lateral");
    expectRefused(law, {{"gain_yaw", -1.0}}, "gain_yaw");
  }
  expectRefused("sh_add", {{"crossover_frequency_hz", -2.0}}, "crossover_frequency_hz");
}

// Eq. 4.4.1: the same table on the estimated acceleration; the velocity no longer decides.
TEST_F(ControlLaws, AddSwitchesOnTheAcceleration) {
  use("add");
  sample_.bogie().z_rate_m_s = -0.1;
  setBounceAcceleration(1.0, 0.05);
  EXPECT_DOUBLE_EQ(computeRear(), 0.5 * kGainZ * 0.1);  // the force is still eq. 4.3.1's
  setBounceAcceleration(-1.0, -0.05);
  EXPECT_DOUBLE_EQ(computeRear(), 0.5 * kGainZ * 0.1);
  setBounceAcceleration(1.0, -0.05);
  EXPECT_EQ(computeRear(), 0.0);
  setBounceAcceleration(-1.0, 0.05);
  EXPECT_EQ(computeRear(), 0.0);
  setBounceAcceleration(0.0, 0.05);
  EXPECT_EQ(computeRear(), 0.0);
}

TEST_F(ControlLaws, AddReferenceOneTestsTheUpperEnd) {
  sample_.bogie().z_rate_m_s = 0.1;
  setBounceAcceleration(1.0, 0.05);
  sample_.front().upper_acc_m_s2 = -1.0;
  use("add", {{"reference", 1.0}});
  const std::vector<double> forces = compute();
  EXPECT_DOUBLE_EQ(forces[0], -0.5 * kGainZ * 0.1);
  EXPECT_EQ(forces[1], 0.0);
}

// u_R = -(alpha c_max dL' + (1 - alpha) c_max xdot) where xdot dL' > 0.
TEST_F(ControlLaws, LinearSkyHookBlendsItsRates) {
  use("linear_skyhook");
  setBounce(0.1, 0.05);
  EXPECT_DOUBLE_EQ(computeRear(), -(0.5 * 150000.0 * 0.05 + 0.5 * 150000.0 * 0.1));
  setBounce(-0.1, -0.05);
  EXPECT_DOUBLE_EQ(computeRear(), 0.5 * 150000.0 * 0.05 + 0.5 * 150000.0 * 0.1);
  setBounce(0.1, -0.05);
  EXPECT_EQ(computeRear(), 0.0);
  setBounce(-0.1, 0.05);
  EXPECT_EQ(computeRear(), 0.0);

  use("linear_skyhook", {{"alpha", 1.0}, {"c_max", 2e5}});
  setBounce(0.1, 0.05);
  EXPECT_DOUBLE_EQ(computeRear(), -2e5 * 0.05);  // a plain c_max damper while active
  use("linear_skyhook", {{"alpha", 0.0}, {"reference", 1.0}});
  sample_.rear().upper_rate_m_s = 0.2;
  EXPECT_DOUBLE_EQ(computeRear(), -150000.0 * 0.2);  // a pure sky-hook on the upper end
}

TEST_F(ControlLaws, LinearSkyHookRefusesBadParameters) {
  expectRefused("linear_skyhook", {{"alpha", 1.5}}, "alpha must be in [0, 1], got 1.5");
  expectRefused("linear_skyhook", {{"c_max", -1.0}}, "c_max");
  expectRefused("linear_skyhook", {{"reference", 0.5}}, "reference");
}

// PDD cancels the spring, u_R = k dL, where dL dL' < 0; elsewhere it asks nothing.
TEST_F(ControlLaws, PddCancelsTheSpringWhereItCan) {
  use("pdd");
  const double k = sample_.rear().spring_stiffness_N_per_m;
  const auto set = [&](double elongation, double rate) {
    sample_.rear().elongation_m = elongation;
    sample_.rear().elongation_rate_m_s = rate;
  };
  set(0.002, -0.01);  // stretched and closing: the damper can pull the spring's force back
  EXPECT_DOUBLE_EQ(computeRear(), k * 0.002);
  set(-0.002, 0.01);
  EXPECT_DOUBLE_EQ(computeRear(), -k * 0.002);
  set(0.002, 0.01);
  EXPECT_EQ(computeRear(), 0.0);
  set(-0.002, -0.01);
  EXPECT_EQ(computeRear(), 0.0);
  set(0.0, 0.01);
  EXPECT_EQ(computeRear(), 0.0);

  use("pdd", {{"stiffness_factor", 0.5}});
  set(0.002, -0.01);
  EXPECT_DOUBLE_EQ(computeRear(), 0.5 * k * 0.002);
  expectRefused("pdd", {{"stiffness_factor", -1.0}}, "stiffness_factor");
}

// Groundhook: u_R = g zdot_W where zdot_W dL' < 0.
TEST_F(ControlLaws, GroundhookHooksTheWheelset) {
  use("groundhook");
  sample_.bogie().z_rate_m_s = 0.3;  // must not matter
  const auto set = [&](double wheelset_rate, double rate) {
    sample_.rear().lower_rate_m_s = wheelset_rate;
    sample_.rear().elongation_rate_m_s = rate;
  };
  set(0.2, -0.1);  // the wheelset rises into a compressing damper: hold it down
  EXPECT_DOUBLE_EQ(computeRear(), 150000.0 * 0.2);
  set(-0.2, 0.1);
  EXPECT_DOUBLE_EQ(computeRear(), -150000.0 * 0.2);
  set(0.2, 0.1);
  EXPECT_EQ(computeRear(), 0.0);
  set(-0.2, -0.1);
  EXPECT_EQ(computeRear(), 0.0);
  set(0.0, -0.1);
  EXPECT_EQ(computeRear(), 0.0);

  use("groundhook", {{"gain", 3e5}});
  set(0.2, -0.1);
  EXPECT_DOUBLE_EQ(computeRear(), 3e5 * 0.2);
  expectRefused("groundhook", {{"gain", -1.0}}, "gain must be");
}

// Mixed SkyHook-ADD: slow motion (|xddot| <= 2 pi f_c |xdot|) follows SkyHook's table, fast motion
// ADD's. Each case below is one where the two tables disagree.
TEST_F(ControlLaws, ShAddPicksItsConditionByFrequency) {
  use("sh_add");  // f_c = 9 Hz: alpha = 56.5 rad/s
  setBounce(0.1, 0.05);
  setBounceAcceleration(-1.0, 0.05);  // slow: SkyHook says active, ADD not
  EXPECT_DOUBLE_EQ(computeRear(), -0.5 * kGainZ * 0.1);
  setBounce(0.1, -0.05);
  setBounceAcceleration(-1.0, -0.05);  // slow: ADD would say active, SkyHook not
  EXPECT_EQ(computeRear(), 0.0);
  setBounce(0.01, -0.05);
  setBounceAcceleration(-10.0, -0.05);  // fast (10 > 0.57): ADD's table
  EXPECT_DOUBLE_EQ(computeRear(), -0.5 * kGainZ * 0.01);
  setBounce(0.01, 0.05);
  setBounceAcceleration(-10.0, 0.05);
  EXPECT_EQ(computeRear(), 0.0);

  // 10 m/s^2 at 0.1 m/s is 100 rad/s: fast for f_c = 9 Hz, slow for f_c = 20 Hz (126 rad/s).
  setBounce(0.1, -0.05);
  setBounceAcceleration(-10.0, -0.05);
  EXPECT_DOUBLE_EQ(computeRear(), -0.5 * kGainZ * 0.1);
  use("sh_add", {{"crossover_frequency_hz", 20.0}});
  EXPECT_EQ(computeRear(), 0.0);
}

}  // namespace
}  // namespace railsim
