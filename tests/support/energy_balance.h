// Simbody's power balance, watched at every step end: the work the wheelsets put in, W, equals
// the change of stored energy plus what the dampers dissipated, D (EnergyMonitorImpl). Pass
// watch(state) as simulateSimbody's on_step.
#pragma once

#include <algorithm>
#include <cmath>

#include <memory>

#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "track/track_profile.h"
#include "track/wheelset_excitation.h"

namespace railsim::test {

class EnergyBalanceWatch {
 public:
  // The stored energy at the start, with the track's prescribed motion at t = 0 applied.
  explicit EnergyBalanceWatch(const SimbodyVehicle& vehicle) : vehicle_(vehicle) {
    SimTK::State start = vehicle.getDefaultState();
    vehicle.getSystem().prescribe(start);  // the track is not at zero at t = 0
    vehicle.getSystem().realize(start, SimTK::Stage::Acceleration);
    initial_ = vehicle.calcStoredEnergy(start);
  }

  void operator()(const SimTK::State& state) {
    const EnergyMonitorImpl& monitor = vehicle_.getEnergyMonitor();
    const double work = monitor.getInputWork(state);
    dissipated_ = monitor.getDissipatedEnergy(state);
    const double balance = work - (vehicle_.calcStoredEnergy(state) - initial_) - dissipated_;
    largest_work_ = std::max(largest_work_, std::abs(work));
    worst_ = std::max(worst_, std::abs(balance));
    monotonic_ = monotonic_ && dissipated_ >= previous_dissipated_;
    previous_dissipated_ = dissipated_;
  }

  double getWorstImbalance() const { return worst_; }      // max |W - dE - D|, J
  double getLargestWork() const { return largest_work_; }  // max |W|, J
  double getDissipated() const { return dissipated_; }     // D at the last step end, J
  bool isDissipationMonotonic() const { return monotonic_; }

 private:
  const SimbodyVehicle& vehicle_;
  double initial_ = 0.0, worst_ = 0.0, largest_work_ = 0.0;
  double dissipated_ = 0.0, previous_dissipated_ = 0.0;
  bool monotonic_ = true;
};

// The semi-active dampers of a controlled run, watched at every step end: their largest current,
// their own dissipation (a trapezoidal sum of -u_F dL': only its size matters), and whether every
// one dissipated at every step end (u_F dL' <= 0). Pass watch(state) from simulateSimbody's
// on_step.
class SemiActiveDamperWatch {
 public:
  explicit SemiActiveDamperWatch(const SimbodyVehicle& vehicle) : vehicle_(vehicle) {}

  void operator()(const SimTK::State& state) {
    double power = 0.0;
    for (int d = 0; d < vehicle_.getNumDampers(); ++d) {
      const ElementOutput out = vehicle_.getDamper(d).getOutput(state);
      dissipative_ = dissipative_ && out.upper_force_N * out.elongation_rate_m_s <= 0.0;
      power += out.dissipated_power_W;
      largest_current_ = std::max(largest_current_, vehicle_.getDamper(d).getCurrent(state));
    }
    dissipated_ += 0.5 * (power + previous_power_) * (state.getTime() - previous_time_);
    previous_power_ = power, previous_time_ = state.getTime();
  }

  double getLargestCurrent() const { return largest_current_; }
  double getDissipated() const { return dissipated_; }  // J
  bool isDissipative() const { return dissipative_; }

 private:
  const SimbodyVehicle& vehicle_;
  double largest_current_ = 0.0, dissipated_ = 0.0, previous_power_ = 0.0, previous_time_ = 0.0;
  bool dissipative_ = true;
};

struct EnergyBalanceRun {
  double worst_imbalance_J = 0.0, largest_work_J = 0.0;
};

// The energy-balance run: 2 s on 24 sines from 55.6 to 0.463 m (2 mm the longest) at 100 km/h,
// Simbody at accuracy 1e-8; `on_step(vehicle, state)` sees every step end too.
template <class OnStep>
EnergyBalanceRun runOnBroadbandTrack(const VehicleDescription& v, OnStep on_step) {
  const auto profile =
      std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(55.6, 0.463, 24, 2e-3));
  const ProfileExcitation track(profile, 100 / 3.6, calcWheelsetOffsets(v));
  const SimbodyVehicle simbody(v, track);
  SimulationOptions options;
  options.duration_s = 2.0;
  options.accuracy = 1e-8;
  EnergyBalanceWatch watch(simbody);
  simulateSimbody(simbody, options, [&](const SimTK::State& s) {
    watch(s);
    on_step(simbody, s);
  });
  return {watch.getWorstImbalance(), watch.getLargestWork()};
}

}  // namespace railsim::test
