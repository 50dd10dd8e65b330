// The flexible bodies' modal matrices M_m, K_m, R_m (thesis 3.1.6-3.1.9) on the layout's bending
// coordinates, shared by the vertical and the any-plane linear models.
#pragma once

#include <Eigen/Dense>

#include "run/vehicle_layout.h"

namespace railsim {

// Adds each bending mode's modal mass m, stiffness m w^2 and damping 2 zeta m w on its diagonal
// entry of matrices over x = {x_C; x_F}.
inline void addModalMatrices(const VehicleLayout& layout, Eigen::MatrixXd& mass,
                             Eigen::MatrixXd& damping, Eigen::MatrixXd& stiffness) {
  const VehicleDescription& v = layout.getVehicle();
  for (size_t f = 0; f < v.flexible_bodies.size(); ++f) {
    const std::vector<BendingMode>& modes = v.flexible_bodies[f].modes;
    for (size_t i = 0; i < modes.size(); ++i) {
      const int k = layout.getBendingIndex(static_cast<int>(f), static_cast<int>(i));
      const double m = modes[i].modal_mass_kg, w = modes[i].angular_frequency_rad_s;
      mass(k, k) += m;
      stiffness(k, k) += m * w * w;
      damping(k, k) += 2.0 * modes[i].damping_ratio * m * w;
    }
  }
}

}  // namespace railsim
