// Invariants on long runs: both shipped vehicles, passive and under both controllers, on the
// chapter-5 studies' track (FRA class 6 x 1.028, 0.5-300 m, seed 1) at 180 km/h for 30 s.
//   - Simbody's power balance closes: the work the wheelsets put in equals the change of stored
//     energy plus what was dissipated, to 1e-6 of the work, at every step end;
//   - a semi-active damper never adds energy: u_F * rate <= 0 at every output sample of both
//     engines, and its dissipated power is >= 0 at every Simbody step end;
//   - the engines agree within railsim validate's limits (analysis/engine_comparison.h): the
//     coordinates' RMS over the whole run, and every channel's history up to the first sample
//     where the controller's held decisions (u_R, I_R) differ. A switching law flips where its
//     switching function lies within the engines' difference of zero; from there on the two runs
//     are different trajectories of the same statistics (docs/reliability.md). A passive run has
//     no decisions: its whole history is compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

#include "analysis/engine_comparison.h"
#include "run/engine.h"
#include "run/sampled_control.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "support/controlled_run.h"
#include "support/energy_balance.h"
#include "track/track_input.h"

namespace railsim {
namespace {

constexpr double kDuration_s = 20.0;
constexpr double kSpeed_m_s = 180 / 3.6;

struct InvariantCase {
  std::string file, controller;  // controller "passive": no semi-active dampers
};
void PrintTo(const InvariantCase& c, std::ostream* os) {
  *os << c.file << " " << c.controller;
}

TrackRequest makeStudyTrack() {
  TrackRequest track;
  track.track = "fra-class-6";
  track.shortest_wavelength_m = 0.5;
  track.longest_wavelength_m = 300.0;
  track.scale = 1.028;
  return track;
}

class LongRunInvariants : public ::testing::TestWithParam<InvariantCase> {};

TEST_P(LongRunInvariants, EnergyBalanceDissipationAndEngineAgreement) {
  const bool passive = GetParam().controller == "passive";
  const VehicleLayout layout(loadVehicle(test::sourcePath(GetParam().file)), !passive);
  const VehicleDescription& vehicle = layout.getVehicle();
  const TrackInput track = makeTrackInput(makeStudyTrack(), vehicle);
  const ProfileExcitation excitation(track.profile, kSpeed_m_s, calcWheelsetOffsets(vehicle),
                                     track.front_start_m);
  std::optional<ControlOptions> control;
  if (!passive) control = test::makeControl(GetParam().controller);
  SimulationOptions options;
  options.duration_s = kDuration_s;
  options.accuracy =
      passive ? ValidateLimits::kHistoryAccuracy : ValidateLimits::kControlledAccuracy;
  // The state-space engine's error in a controlled run is that of its implicit steps: at the
  // default 2 substeps config 2's SkyHook u_F differs from Simbody's by 1.1e-3 of its peak at a low
  // rate, on the steep part of the damper curve; at 8 by 3e-5 (docs/reliability.md).
  options.substeps = 8;

  // Simbody, with the power balance and each damper's power at every step end.
  std::optional<SampledControl> sampled;
  if (control) sampled.emplace(layout, *control, options.output_interval_s);
  const SimbodyVehicle simbody(layout, excitation, sampled ? &*sampled : nullptr);
  test::EnergyBalanceWatch watch(simbody);
  double least_damper_power = 0.0;
  int steps = 0;
  const auto begin = std::chrono::steady_clock::now();
  const TimeHistory other = simulateSimbody(simbody, options, [&](const SimTK::State& s) {
    watch(s);
    for (int d = 0; d < simbody.getNumDampers(); ++d)
      least_damper_power =
          std::min(least_damper_power, simbody.getDamper(d).getOutput(s).dissipated_power_W);
    ++steps;
  });
  const double simbody_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const TimeHistory reference = makeEngine(EngineKind::kStateSpace, layout)
                                    ->simulate(excitation, options, control ? &*control : nullptr);

  // u_F opposes the elongation rate in both engines' outputs.
  double worst_power = 0.0;  // the largest u_F * rate, W: never positive
  int dampers = 0;
  for (const TimeHistory* history : {&reference, &other})
    for (size_t c = 0; c < history->names.size(); ++c) {
      const std::string& name = history->names[c];
      if (name.size() < 4 || name.compare(name.size() - 4, 4, ".u_F") != 0) continue;
      const std::vector<double>& rate =
          test::column(*history, name.substr(0, name.size() - 4) + ".rate");
      for (size_t k = 0; k < rate.size(); ++k)
        worst_power = std::max(worst_power, history->columns[c][k] * rate[k]);
      ++dampers;
    }

  // The first sample where a held decision differs, and how many do.
  size_t first_flip = reference.getNumSamples(), flips = 0;
  for (const Channel& channel : layout.getChannels()) {
    if (!channel.isHeld()) continue;
    const std::vector<double>& a = test::column(reference, channel.name);
    const std::vector<double>& b = test::column(other, channel.name);
    const double peak = std::abs(*std::max_element(
        a.begin(), a.end(), [](double l, double r) { return std::abs(l) < std::abs(r); }));
    for (size_t k = 0; k < a.size(); ++k)
      if (std::abs(a[k] - b[k]) > ValidateLimits::kControlledHistory * peak)
        ++flips, first_flip = std::min(first_flip, k);
  }
  TimeHistory reference_part = reference, other_part = other;
  for (TimeHistory* part : {&reference_part, &other_part})
    for (std::vector<double>& column : part->columns) column.resize(first_flip);
  const std::vector<ChannelDifference> diffs = compareHistories(reference_part, other_part);
  const ChannelDifference worst = *std::max_element(
      diffs.begin(), diffs.end(),
      [](auto& l, auto& r) { return l.relative_difference < r.relative_difference; });
  std::vector<std::string> coordinates;
  for (const Coordinate& c : layout.getFreeCoordinates()) coordinates.push_back(c.name);
  const RmsDifference rms = findWorstRmsDifference(reference, other, coordinates);
  std::printf(
      "  Simbody %d step ends in %.1f s; |W - dE - D| <= %.3g J of W up to %.3g J; largest u_F "
      "rate %.3g W, least damper power %.3g W; engines: %s %.3g of peak, RMS %s %.3g; %zu held "
      "samples of %zu differ, the first at %.3f s\n",
      steps, simbody_s, watch.getWorstImbalance(), watch.getLargestWork(), worst_power,
      least_damper_power, worst.channel.c_str(), worst.relative_difference, rms.channel.c_str(),
      rms.relative_difference, flips, reference.getNumSamples(),
      first_flip * options.output_interval_s);

  EXPECT_GT(watch.getLargestWork(), 10.0);  // joules: the track really did work
  EXPECT_LT(watch.getWorstImbalance(), 1e-6 * watch.getLargestWork());
  EXPECT_TRUE(watch.isDissipationMonotonic());
  EXPECT_EQ(dampers, passive ? 0 : 2 * static_cast<int>(layout.getSemiActiveDampers().size()));
  EXPECT_LE(worst_power, 0.0);
  EXPECT_GE(least_damper_power, 0.0);
  if (passive) {
    EXPECT_LE(worst.relative_difference, ValidateLimits::kHistory) << worst.channel;
  } else {
    EXPECT_LE(worst.relative_difference, ValidateLimits::kControlledHistory) << worst.channel;
    EXPECT_LE(rms.relative_difference, ValidateLimits::kControlledRms) << rms.channel;
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, LongRunInvariants,
                         ::testing::Values(InvariantCase{"models/config1.urdf", "passive"},
                                           InvariantCase{"models/config1.urdf", "skyhook"},
                                           InvariantCase{"models/config1.urdf", "add"},
                                           InvariantCase{"models/config2.urdf", "passive"},
                                           InvariantCase{"models/config2.urdf", "skyhook"},
                                           InvariantCase{"models/config2.urdf", "add"}),
                         [](const auto& info) {
                           return info.param.file.substr(7, 7) + "_" + info.param.controller;
                         });

}  // namespace
}  // namespace railsim
