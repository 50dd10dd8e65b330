// Numerical linearization of the Simbody vehicle about its equilibrium, into the state-space
// model's layout v = {x_F'; x_F; y} (the same coordinates in the same order), so that both engines'
// A go through the same modal analysis and can be compared entry by entry.
#pragma once

#include <Eigen/Dense>

#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"

namespace railsim {

// dv'/dv by central differences of step `step` (m, rad, m/s, ...) around the default state, with
// the wheelsets at rest. Simbody's exact kinematics is linear to O(step^2) there.
Eigen::MatrixXd calcSimbodyStateMatrix(const SimbodyVehicle& vehicle, const StateSpaceModel& layout,
                                       double step = 1e-6);

}  // namespace railsim
