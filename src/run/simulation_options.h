// Settings shared by both engines' time-domain simulations, and the control of a semi-active run.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "run/controller.h"

namespace railsim {

// A run that started and then failed (the CLI's exit status 3), as opposed to bad input.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SimulationOptions {
  double duration_s = 5.0;
  // Sampling of the recorded history. The passive state-space engine also steps at this interval
  // (its discretisation is exact for the cubic input it interpolates, so the interval only bounds
  // how well the track's content is resolved); the controlled one takes `substeps` steps per
  // interval.
  double output_interval_s = 1e-3;
  // Simbody: the error-controlled integrator's accuracy, relative to amplitude_scale_m: the local
  // error allowed per step is about accuracy * amplitude_scale_m on every displacement (and the
  // same over 1 s on every velocity). Simbody's default unit weights would measure it against 1 m,
  // far above the millimetres of track irregularity.
  double accuracy = 1e-4;
  double amplitude_scale_m = 1e-3;
  // The state-space engine's steps per output interval in a controlled run (the closed loop is
  // nonlinear, so the step sets the error). Two per 1 ms keep the worst channel of both shipped
  // vehicles within 2.2e-4 of its peak of a run with 32; one step gave 2.4e-3
  // (docs/validation.md).
  int substeps = 2;
  // Wall-clock budget of one run, s; 0: none. Past it the run stops with SimulationError.
  double wall_budget_s = 0.0;
  // When set, called now and then (about 4 times a second) with the simulated time reached.
  std::function<void(double)> on_progress;
};

// A run's wall clock, for both engines: each calls reached(t) at every output sample. Throws
// SimulationError, naming the time reached, once the run exceeds options.wall_budget_s.
class RunClock {
 public:
  explicit RunClock(const SimulationOptions& options);
  void reached(double time_s) {
    if (++calls_ % 64 == 0) check(time_s);  // the clock costs more than a state-space step
  }

 private:
  void check(double time_s);

  const SimulationOptions& options_;
  std::chrono::steady_clock::time_point start_, last_report_;
  long calls_ = 0;
};

// The memory a run's history may take: half the machine's memory, at most 8 GiB.
double getMemoryBudgetBytes();

// Throws std::invalid_argument for a duration or interval that is not a positive number, an
// interval longer than the duration or that does not divide it, an accuracy outside
// [1e-12, 0.1], or a history (samples x `channels` doubles) over getMemoryBudgetBytes(). Both
// engines call it before allocating.
void checkSimulationOptions(const SimulationOptions& options, size_t channels);

// A semi-active run: the controller and the sampling around it (thesis ch. 4). Every value here is
// recorded with the results.
struct ControlOptions {
  std::shared_ptr<const ControllerPlugin> plugin;
  std::vector<ControllerParameter> parameters;  // resolved: every parameter with its value
  double kpc = 1.0;                             // K_PC: scales u_R, F_min and F_max
  // The controller runs at t = 0, T, 2T, ...; I_R is held in between. The recorded output
  // interval must divide T (both engines then see the same sample instants).
  double sample_time_s = 1e-3;
  // Cut-off of the second-order Butterworth low-pass ahead of the backward difference that
  // estimates accelerations from the sampled velocities (thesis section 4.4); below 1/(2T).
  double acceleration_filter_Hz = 100.0;
  // tau of every damper's current lag; <= 0 keeps each curve's own time_constant.
  double time_constant_s = 0.0;
};

}  // namespace railsim
