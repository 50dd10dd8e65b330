// Time-domain simulation of the Simbody vehicle with Simbody's error-controlled Runge-Kutta-Merson
// integrator, recording the channels of makeChannelNames() at the output interval. The integrator
// takes the steps its accuracy needs; the channels are evaluated at the step ends (where the
// integrator has realized the state anyway) and resampled to the output times by cubic Lagrange
// interpolation through the four surrounding step ends, the same order as the method's own error.
#pragma once

#include <functional>

#include "analysis/simulation_options.h"
#include "analysis/time_history.h"
#include "model/vehicle_description.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"

namespace railsim {

// Starts from equilibrium at t = 0. `layout` names the channels and orders the coordinates.
// `on_step`, when given, sees every step end's state, realized to Stage::Acceleration.
TimeHistory simulateSimbody(const SimbodyVehicle& vehicle, const VehicleDescription& description,
                            const StateSpaceModel& layout, const SimulationOptions& options,
                            const std::function<void(const SimTK::State&)>& on_step = {});

}  // namespace railsim
