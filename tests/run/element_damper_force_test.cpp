// The passive damper's force "<element>.damper_force": which elements have one and where it is
// recorded, and both engines filling it: spring plus damper is the element's force, the damper
// dissipates, and the two engines agree on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "analysis/engine_comparison.h"
#include "model/model_loader.h"
#include "run/engine.h"
#include "support/controlled_run.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

std::vector<std::string> namesOfKind(const VehicleLayout& layout, ChannelKind kind) {
  std::vector<std::string> names;
  for (const Channel& c : layout.getChannels())
    if (c.kind == kind) names.push_back(c.name);
  return names;
}

TEST(ElementDamperForceChannels, OnePerPassiveSpringDamperRightAfterTheElementForces) {
  const std::vector<std::string> primaries = {"primary_11.damper_force", "primary_12.damper_force",
                                              "primary_21.damper_force", "primary_22.damper_force"};
  std::vector<std::string> config1 = primaries;
  config1.push_back("secondary_1.damper_force");
  config1.push_back("secondary_2.damper_force");
  const VehicleDescription v1 = loadVehicle(test::sourcePath("models/config1.urdf"));
  const VehicleDescription v2 = loadVehicle(test::sourcePath("models/config2.urdf"));
  EXPECT_EQ(namesOfKind(VehicleLayout(v1), ChannelKind::kElementDamperForce), config1);
  // Config 2's secondaries are Nishimura air springs: their damper is in series, no channel.
  EXPECT_EQ(namesOfKind(VehicleLayout(v2), ChannelKind::kElementDamperForce), primaries);
  // Semi-active: the primaries' dampers are replaced, only config 1's secondaries keep theirs.
  EXPECT_EQ(namesOfKind(VehicleLayout(v1, true), ChannelKind::kElementDamperForce),
            std::vector<std::string>({"secondary_1.damper_force", "secondary_2.damper_force"}));
  EXPECT_TRUE(namesOfKind(VehicleLayout(v2, true), ChannelKind::kElementDamperForce).empty());

  // Right after the element forces (before a semi-active damper's), in N, on their element.
  for (const VehicleLayout& layout : {VehicleLayout(v1), VehicleLayout(v1, true)}) {
    const std::vector<Channel>& channels = layout.getChannels();
    size_t first = 0;
    while (channels[first].kind != ChannelKind::kElementDamperForce) ++first;
    ASSERT_GT(first, 0u);
    EXPECT_EQ(channels[first - 1].name, "secondary_2.force");
    for (size_t c = first;
         c < channels.size() && channels[c].kind != ChannelKind::kDamperRequiredForce; ++c) {
      EXPECT_EQ(channels[c].kind, ChannelKind::kElementDamperForce) << channels[c].name;
      EXPECT_EQ(channels[c].unit, "N");
      EXPECT_EQ(layout.getVehicle().elements[channels[c].index].name + ".damper_force",
                channels[c].name);
    }
  }
  // Time, 4 wheelset inputs, 8 coordinates and 8 accelerations, 2 support points' z and acc, 6
  // element forces, then 6 (config 1) or 4 (config 2) damper forces.
  EXPECT_EQ(VehicleLayout(v1).getChannels().size(), 37u);
  EXPECT_EQ(VehicleLayout(v2).getChannels().size(), 35u);
}

// A passive run of each engine on ORE B176 low (seed 1) at 130 km/h, as `railsim simulate`.
class PassiveDamperForce : public ::testing::TestWithParam<std::string> {
 protected:
  PassiveDamperForce()
      : layout_(loadVehicle(test::sourcePath(GetParam()))),
        track_(test::makeRandomExcitation(layout_.getVehicle(), 130.0)) {}

  TimeHistory simulate(EngineKind engine, double accuracy, double duration_s) const {
    SimulationOptions options;
    options.duration_s = duration_s;
    options.accuracy = accuracy;
    return makeEngine(engine, layout_)->simulate(track_, options);
  }

  // Element e's elongation at every sample, from its ends' positions (the layout's body points)
  // and the recorded coordinates: z + dx f(theta) + sum Phi_i G_i. The state-space model is
  // linear, f(theta) = theta; Simbody rotates the body exactly, dx sin(theta) + dz (cos(theta) -
  // 1), which differs by dx theta^3 / 6, up to 4e-6 of the peak force on this track.
  std::vector<double> calcElongation(const TimeHistory& h, int e, bool exact_rotation) const {
    std::vector<const std::vector<double>*> x;  // {x_C; x_F}
    for (const Coordinate& c : layout_.getConstrainedCoordinates())
      x.push_back(&test::column(h, c.name));
    for (const Coordinate& c : layout_.getFreeCoordinates()) x.push_back(&test::column(h, c.name));
    std::vector<double> elongation(h.getNumSamples(), 0.0);
    for (bool upper : {true, false}) {
      const BodyPoint& p = layout_.getEnd(e, upper);
      const int pitch = layout_.getPitchIndex(p.body);
      for (size_t k = 0; k < elongation.size(); ++k) {
        double z = (*x[layout_.getBounceIndex(p.body)])[k];
        if (pitch >= 0) {
          const double theta = (*x[pitch])[k];
          z += exact_rotation ? p.offset_from_com_m[0] * std::sin(theta) +
                                    p.offset_from_com_m[2] * (std::cos(theta) - 1.0)
                              : p.offset_from_com_m[0] * theta;
        }
        for (size_t i = 0; i < p.mode_shapes.size(); ++i)
          z += p.mode_shapes[i] * (*x[layout_.getBendingIndex(p.flexible, static_cast<int>(i))])[k];
        elongation[k] += upper ? z : -z;
      }
    }
    return elongation;
  }

  std::vector<int> dampedElements() const {
    std::vector<int> elements;
    for (const Channel& c : layout_.getChannels())
      if (c.kind == ChannelKind::kElementDamperForce) elements.push_back(c.index);
    return elements;
  }

  VehicleLayout layout_;
  ProfileExcitation track_;
};

// The spring's force on the upper end, -k dL, plus "<element>.damper_force" is "<element>.force"
// at every sample, to round-off; and the damper dissipates: over the run the mean of its force on
// the upper end times the elongation rate (central differences of dL) is negative, -c times the
// rate's mean square (central differences lose a little of the rate at 1 ms: 0.07-0.4 % here).
// Simbody's samples interpolate its step ends, and -k dL at an interpolated pitch is not the
// interpolated -k dL: 6e-10 of the peak with the steps of the default accuracy 1e-4, 7e-13 at 1e-7
// (the state-space engine's 6e-15 is round-off).
TEST_P(PassiveDamperForce, SpringPlusDamperIsTheElementForceAndTheDamperDissipates) {
  ASSERT_FALSE(dampedElements().empty());
  for (EngineKind engine : {EngineKind::kStateSpace, EngineKind::kSimbody}) {
    const TimeHistory h = simulate(engine, 1e-7, 5.0);
    const double dt = h.columns[0][1] - h.columns[0][0];
    for (int e : dampedElements()) {
      const SuspensionElement& element = layout_.getVehicle().elements[e];
      const std::string what = std::string(getEngineName(engine)) + " " + element.name;
      const std::vector<double>& force = test::column(h, element.name + ".force");
      const std::vector<double>& damper = test::column(h, element.name + ".damper_force");
      const std::vector<double> dl = calcElongation(h, e, engine == EngineKind::kSimbody);
      double peak = 0.0, worst = 0.0;
      for (size_t k = 0; k < force.size(); ++k) {
        peak = std::max(peak, std::abs(force[k]));
        const double spring = -element.stiffness_N_per_m * dl[k];
        worst = std::max(worst, std::abs(spring + damper[k] - force[k]));
      }
      double power = 0.0, rate_squared = 0.0;
      for (size_t k = 1; k + 1 < force.size(); ++k) {
        const double rate = (dl[k + 1] - dl[k - 1]) / (2.0 * dt);
        power += damper[k] * rate;
        rate_squared += rate * rate;
      }
      power /= force.size() - 2;
      rate_squared /= force.size() - 2;
      const double ratio = power / (-element.damping_N_s_per_m * rate_squared);
      std::printf(
          "  %s: |-k dL + damper - force| <= %.3g of its peak %.4g N; mean damper force x "
          "rate %.4g W, %.5f of -c mean rate^2\n",
          what.c_str(), worst / peak, peak, power, ratio);
      EXPECT_LT(worst, 1e-11 * peak) << what;
      EXPECT_LT(power, 0.0) << what;
      EXPECT_NEAR(ratio, 1.0, 0.01) << what;
    }
  }
}

// The engines' comparison (railsim validate's, every channel against its peak) covers the new
// channels: Simbody at a tight accuracy matches the state-space engine on each.
TEST_P(PassiveDamperForce, EnginesAgreeOnIt) {
  const std::vector<ChannelDifference> differences = compareHistories(
      simulate(EngineKind::kStateSpace, 1e-4, 2.0), simulate(EngineKind::kSimbody, 1e-9, 2.0));
  for (int e : dampedElements()) {
    const std::string name = layout_.getVehicle().elements[e].name + ".damper_force";
    const auto d = std::find_if(differences.begin(), differences.end(),
                                [&](const ChannelDifference& c) { return c.channel == name; });
    ASSERT_NE(d, differences.end()) << name;
    std::printf("  %s: peak %.4g N, rel. diff %.3g\n", name.c_str(), d->peak,
                d->relative_difference);
    EXPECT_GT(d->peak, 100.0) << name;
    EXPECT_LT(d->relative_difference, 1e-4) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Vehicles, PassiveDamperForce,
                         ::testing::Values("models/config1.urdf", "models/config2.urdf"),
                         [](const auto& info) { return info.param.substr(7, 7); });

}  // namespace
}  // namespace railsim
