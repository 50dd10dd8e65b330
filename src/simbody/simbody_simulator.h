// Time-domain simulation of the Simbody vehicle with Simbody's error-controlled Runge-Kutta-Merson
// integrator, recording the channels of makeChannelNames() at the output interval. The integrator
// takes the steps its accuracy needs; each sample is a cubic Hermite interpolation of the state
// between the surrounding step ends (from their states and derivatives), with the track input
// re-prescribed exactly, realized to accelerations. For a fourth-order method the interpolation
// error stays of the order of the step's own error.
#pragma once

#include "analysis/simulation_options.h"
#include "analysis/time_history.h"
#include "model/vehicle_description.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"

namespace railsim {

// Starts from equilibrium at t = 0. `layout` names the channels and orders the coordinates.
TimeHistory simulateSimbody(const SimbodyVehicle& vehicle, const VehicleDescription& description,
                            const StateSpaceModel& layout, const SimulationOptions& options);

}  // namespace railsim
