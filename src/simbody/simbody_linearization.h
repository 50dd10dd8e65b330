// Numerical linearization of the Simbody vehicle about its equilibrium, into its layout's order
// v = {x_F'; x_F; y} (the linear models' coordinates and internal states in the same order), so
// that both engines' A go through the same modal analysis and can be compared entry by entry.
#pragma once

#include <Eigen/Dense>

#include "simbody/simbody_vehicle.h"

namespace railsim {

// dv'/dv by central differences of step `step` (m, rad, m/s, ...) around the default state, with
// the wheelsets at rest (at the vehicle's track speed, which the contact needs). Simbody's exact
// kinematics is linear to O(step^2) there. A Nishimura pair's two sides y_+ and y_- give the
// layout's states y = (y_+ + y_-)/2 and roll.y = (y_+ - y_-)/2; a side combination the layout
// leaves out (the pair's bounce state in the lateral plane alone) is decoupled there and held at 0.
Eigen::MatrixXd calcSimbodyStateMatrix(const SimbodyVehicle& vehicle, double step = 1e-6);

}  // namespace railsim
