// Frequency sweeps: the wheelbase filtering behind the lobes of Fig. 3.9 (Table 3.8), the quasi-
// static limit, the phase reference against a time-domain run, and the Nishimura air spring's
// dynamic stiffness limits.
#include "analysis/frequency_sweeps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "analysis/frequency_response.h"
#include "model/model_loader.h"
#include "run/engine.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_simulator.h"
#include "support/test_paths.h"
#include "track/track_profile.h"

namespace railsim {
namespace {

class Config1Sweep : public ::testing::Test {
 protected:
  Config1Sweep()
      : vehicle_(loadVehicle(test::sourcePath("models/config1.urdf"))), model_(vehicle_) {}
  std::complex<double> response(double speed_m_s, double wavelength_m, const std::string& channel) {
    const FrequencySweep s = calcFrequencySweep(model_, vehicle_, {{speed_m_s, wavelength_m}});
    for (size_t c = 0; c < s.channels.size(); ++c)
      if (s.channels[c] == channel) return s.response[0][c];
    ADD_FAILURE() << "no channel " << channel;
    return 0.0;
  }
  VehicleDescription vehicle_;
  StateSpaceModel model_;
};

TEST_F(Config1Sweep, BogieSpacingIs2a) {
  EXPECT_DOUBLE_EQ(calcBogieSpacing(vehicle_), 19.0);
}

TEST_F(Config1Sweep, InPhaseBogiesLeaveNoCarbodyPitch) {
  // 2a / lambda = 5 (Table 3.8, 7.31 Hz at 100 km/h): the bogies see the same input, the
  // symmetric vehicle cannot pitch or bend antisymmetrically.
  const double v = 100 / 3.6, lambda = 19.0 / 5;
  const double bounce = std::abs(response(v, lambda, "carbody.z"));
  EXPECT_GT(bounce, 1e-4);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.pitch")), 1e-9 * bounce);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.G2")), 1e-9 * bounce);
}

TEST_F(Config1Sweep, CounterPhaseBogiesLeaveNoCarbodyBounce) {
  // 2a / lambda = 5.5: the bogies see opposite inputs; no bounce, no first bending.
  const double v = 100 / 3.6, lambda = 19.0 / 5.5;
  const double pitch = std::abs(response(v, lambda, "carbody.pitch"));
  EXPECT_GT(pitch, 1e-6);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.z")), 1e-9 * pitch * 9.5);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.G1")), 1e-9 * pitch * 9.5);
}

TEST_F(Config1Sweep, VeryLongWavelengthLiftsTheVehicleRigidly) {
  const double v = 10.0, lambda = 1e6;  // 1e-5 Hz
  for (const char* channel : {"bogie_1.z", "bogie_2.z", "carbody.z", "secondary_1.upper.z"}) {
    EXPECT_NEAR(std::abs(response(v, lambda, channel)), 1.0, 1e-6) << channel;
    // In phase with the track's sine (the wheelbase lead is 2 pi 20.25 m / lambda = 1.3e-4 rad).
    EXPECT_NEAR(std::arg(response(v, lambda, channel)), 0.0, 2e-4) << channel;
  }
}

TEST_F(Config1Sweep, SlowWavesArePhasedByEachBodysPlaceAlongTheTrack) {
  // railsim frf models/config1.urdf --speed 100 --fmin 0.02: quasi-static, each body follows the
  // track under it, which leads the rear wheelset's (the reference) by 2 pi x / lambda.
  const double v = 100 / 3.6, lambda = v / 0.02;
  double rear = INFINITY;
  for (const Body& b : vehicle_.bodies)
    if (b.role == BodyRole::kWheelset) rear = std::min(rear, b.com_position_m[0]);
  for (const char* body : {"bogie_1", "bogie_2", "carbody"}) {
    const auto it = std::find_if(vehicle_.bodies.begin(), vehicle_.bodies.end(),
                                 [&](const Body& b) { return b.name == body; });
    ASSERT_NE(it, vehicle_.bodies.end()) << body;
    const std::complex<double> h = response(v, lambda, std::string(body) + ".z");
    EXPECT_NEAR(std::abs(h), 1.0, 1e-3) << body;
    EXPECT_NEAR(std::arg(h), 2 * M_PI * (it->com_position_m[0] - rear) / lambda, 1e-4) << body;
  }
}

TEST_F(Config1Sweep, ResponseIsTheRatioOfASimulatedRunToItsRearWheelsetInput) {
  // 3 Hz at 100 km/h, between the carbody and bogie modes: every channel's phasor fitted to the
  // steady state of a time-domain run on the harmonic track, over the rear wheelset's input fitted
  // the same way, is the sweep's H (whatever the phasor convention, and wherever the track starts).
  const double v = 100 / 3.6, lambda = v / 3.0, omega = 2 * M_PI * 3.0;
  const ProfileExcitation track(std::make_shared<HarmonicProfile>(lambda, 1e-3), v,
                                calcWheelsetOffsets(vehicle_), 17.0);
  SimulationOptions options;
  options.duration_s = 20.0;  // the slowest mode (carbody bounce) decays by 1e-6 in 14.5 s
  const TimeHistory history =
      StateSpaceSimulator(model_, options.output_interval_s).simulate(track, options);
  const size_t first = static_cast<size_t>(15.0 / options.output_interval_s);
  const auto fit = [&](const std::string& channel) {
    const std::vector<double>& x = history.columns[history.findChannel(channel)];
    return fitPhasor({history.columns[0].begin() + first, history.columns[0].end()},
                     {x.begin() + first, x.end()}, omega);
  };
  const Body* rear = nullptr;
  for (const Body& b : vehicle_.bodies)
    if (b.role == BodyRole::kWheelset && (!rear || b.com_position_m[0] < rear->com_position_m[0]))
      rear = &b;
  ASSERT_NE(rear, nullptr);
  const std::complex<double> input = fit(rear->name + ".z");
  ASSERT_NEAR(std::abs(input), 1e-3, 1e-9);
  const FrequencySweep sweep = calcFrequencySweep(model_, vehicle_, {{v, lambda}});
  double largest = 0.0;
  for (const auto& h : sweep.response[0]) largest = std::max(largest, std::abs(h));
  for (size_t c = 0; c < sweep.channels.size(); ++c) {
    const std::complex<double> h = sweep.response[0][c], simulated = fit(sweep.channels[c]) / input;
    EXPECT_LT(std::abs(simulated - h), 1e-6 * largest + 1e-4 * std::abs(h)) << sweep.channels[c];
  }
  // The carbody bounces visibly here, so its phase is checked too.
  EXPECT_GT(std::abs(response(v, lambda, "carbody.z")), 1e-2);
}

// The 3-D linear model's sweep (frf --plane 3d): on the vertical profile the symmetric coach's
// vertical channels are the vertical sweep's; on the alignment each channel is the ratio of a
// simulated 3-D run's steady state to its rear wheelset's alignment, as above.
TEST(Config1Sweep3d, VerticalInputIsTheVerticalSweepAndAlignmentIsTheSimulatedRatio) {
  const VehicleDescription vehicle = loadVehicle(test::sourcePath("models/config1_3d.urdf"));
  const VehicleLayout layout(vehicle, false, Plane::k3d);
  const LinearModel model(layout);
  const std::vector<SweepPoint> points = makeWavelengthSweep(160 / 3.6, 0.2, 25.0, 60);
  const FrequencySweep vertical = calcFrequencySweep(StateSpaceModel(vehicle), vehicle, points);
  const FrequencySweep three = calcFrequencySweep(model, points, HarmonicInput::kVertical);
  for (size_t c = 0; c < vertical.channels.size(); ++c) {
    const size_t t = std::find(three.channels.begin(), three.channels.end(), vertical.channels[c]) -
                     three.channels.begin();
    ASSERT_LT(t, three.channels.size()) << vertical.channels[c];
    for (size_t k = 0; k < points.size(); ++k)
      EXPECT_LT(std::abs(three.response[k][t] - vertical.response[k][c]),
                1e-9 * std::abs(vertical.response[k][c]) + 1e-12)
          << vertical.channels[c] << " at " << vertical.frequency_Hz[k] << " Hz";
  }
  // The alignment, 2 Hz at 160 km/h, against a 60 s run of the 3-D state-space engine.
  const double v = 160 / 3.6, lambda = v / 2.0, omega = 2 * M_PI * 2.0;
  const ProfileExcitation alignment(std::make_shared<HarmonicProfile>(lambda, 1e-3), v,
                                    calcWheelsetOffsets(vehicle), 11.0);
  TrackExcitation track;
  track.alignment = &alignment, track.speed_m_s = v;
  SimulationOptions options;
  options.duration_s = 60.0;  // the carbody's lateral mode (0.36 Hz, xi 0.12) decays by 1e-6
  const TimeHistory history = makeEngine(EngineKind::kStateSpace, layout)->simulate(track, options);
  const size_t first = static_cast<size_t>(50.0 / options.output_interval_s);
  const auto fit = [&](const std::string& channel) {
    const int c = history.findChannel(channel);
    EXPECT_GT(c, 0) << channel;
    const std::vector<double>& x = history.columns[c];
    return fitPhasor({history.columns[0].begin() + first, history.columns[0].end()},
                     {x.begin() + first, x.end()}, omega);
  };
  const int rear = layout.getWheelsets().front();
  const std::complex<double> input = fit(vehicle.bodies[rear].name + ".alignment");
  ASSERT_NEAR(std::abs(input), 1e-3, 1e-9);
  const FrequencySweep sweep = calcFrequencySweep(model, {{v, lambda}}, HarmonicInput::kAlignment);
  double largest = 0.0;
  for (const auto& h : sweep.response[0]) largest = std::max(largest, std::abs(h));
  EXPECT_GT(largest, 0.5);
  for (size_t c = 0; c < sweep.channels.size(); ++c) {
    if (sweep.channels[c].find(".upper.") != std::string::npos) continue;  // points: not channels
    const std::complex<double> h = sweep.response[0][c], simulated = fit(sweep.channels[c]) / input;
    EXPECT_LT(std::abs(simulated - h), 1e-6 * largest + 1e-4 * std::abs(h)) << sweep.channels[c];
  }
  // No alignment or cross-level input in the vertical plane: refused.
  for (const HarmonicInput lateral : {HarmonicInput::kAlignment, HarmonicInput::kCrossLevel})
    EXPECT_THROW(calcFrequencySweep(LinearModel(VehicleLayout(vehicle)), points, lateral),
                 std::invalid_argument);
  // A slow cross-level (0.02 Hz, 2.2 km) without the weight's terms turns the vehicle rigidly
  // with the track: the carbody rolls one radian per radian. With them its weight leans it
  // further out over the soft secondary (the pendulum term): more than one.
  const auto calcRoll = [&](WeightTerms weight) {
    const FrequencySweep roll = calcFrequencySweep(
        LinearModel(VehicleLayout(vehicle, false, Plane::k3d, weight)),
        makeWavelengthSweep(160 / 3.6, 0.02, 0.03, 2), HarmonicInput::kCrossLevel);
    const size_t c = std::find(roll.channels.begin(), roll.channels.end(), "carbody.roll") -
                     roll.channels.begin();
    EXPECT_LT(c, roll.channels.size());
    return std::abs(roll.response[0].at(c));
  };
  // (up to the dynamics, (f / f_sway)^2 = (0.02 / 0.36)^2 = 3e-3)
  EXPECT_NEAR(calcRoll(WeightTerms::kNone), 1.0, 5e-3);
  EXPECT_GT(calcRoll(WeightTerms::kRoll), 1.1);
}

TEST_F(Config1Sweep, SweepsSpanTheirFrequencies) {
  const std::vector<SweepPoint> a = makeSpeedSweep(10.86, 1.0, 30.0, 30);
  EXPECT_NEAR(a.front().speed_m_s / a.front().wavelength_m, 1.0, 1e-12);
  EXPECT_NEAR(a.back().speed_m_s / a.back().wavelength_m, 30.0, 1e-12);
  const std::vector<SweepPoint> b = makeWavelengthSweep(100 / 3.6, 0.5, 20.0, 3);
  EXPECT_NEAR(b[1].speed_m_s / b[1].wavelength_m, 10.25, 1e-12);
}

TEST(AirSpringStiffness, QuasiStaticAndLockedLimits) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  const SuspensionElement& air = v.elements[4];
  const double k = 67400, k_u = 2.74e6, k_l = 1150800, c = 58800;
  const std::complex<double> slow = calcAirSpringStiffness(air, 1e-6);
  EXPECT_NEAR(slow.real(), k + k_u * k_l / (k_u + k_l), 1e-3);
  EXPECT_NEAR(slow.imag() / 1e-6, k_u * k_u * c / std::pow(k_u + k_l, 2), 1e-3);  // c_eq at 0
  EXPECT_NEAR(calcAirSpringStiffness(air, 1e7).real(), k + k_u, 1.0);
  EXPECT_NEAR(calcAirSpringEquivalentDamping(air, 0.0), slow.imag() / 1e-6, 1e-3);
}

}  // namespace
}  // namespace railsim
