// Settings shared by both engines' time-domain simulations.
#pragma once

namespace railsim {

struct SimulationOptions {
  double duration_s = 5.0;
  // Sampling of the recorded history. The state-space engine also steps at this interval (its
  // discretisation is exact for the cubic input it interpolates, so the interval only bounds how
  // well the track's content is resolved).
  double output_interval_s = 1e-3;
  // Simbody: the error-controlled integrator's accuracy, relative to amplitude_scale_m: the local
  // error allowed per step is about accuracy * amplitude_scale_m on every displacement (and the
  // same over 1 s on every velocity). Simbody's default unit weights would measure it against 1 m,
  // far above the millimetres of track irregularity.
  double accuracy = 1e-4;
  double amplitude_scale_m = 1e-3;
};

}  // namespace railsim
