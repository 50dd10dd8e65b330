// Eigen-analysis of a state matrix A (thesis sections 3.3.2 and 3.4.4): natural frequencies,
// damping ratios and mode shapes, each mode named by the motion that dominates it.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"

namespace railsim {

struct Mode {
  std::complex<double> eigenvalue;  // 1/s; the one with Im >= 0 of a conjugate pair
  // Oscillatory: Im > 0. Otherwise a real eigenvalue (first-order or overdamped motion).
  bool oscillatory = false;
  double damped_angular_frequency_rad_s = 0.0;   // Im(lambda), the thesis's omega_0
  double natural_angular_frequency_rad_s = 0.0;  // |lambda|
  double damping_ratio = 0.0;                    // -Re(lambda) / |lambda|
  double damping_ratio_thesis = 0.0;  // -Re(lambda) / Im(lambda), as the thesis estimates
  std::string name;                   // e.g. "carbody bounce", "bending 1"
  int dominant = -1;                  // index of the dominant free coordinate
  // Per free coordinate: |x_k| with the displacement part scaled to unit 2-norm, and the phase of
  // x_k relative to the dominant coordinate, degrees in (-180, 180].
  std::vector<double> amplitude;
  std::vector<double> phase_deg;
};

// Modes of the state matrix `a` whose state vector is {x_F'; x_F; y} (layout of `model`), sorted by
// natural frequency. The dominant coordinate is the one holding the largest share of the mode's
// kinetic energy (M_FF |x_k|^2): the comparison of a metre with a radian is avoided. A repeated
// eigenvalue (within 1e-7 relative, e.g. two identical bogies' pitch) gets the basis of its
// eigenspace in which each mode moves one of the cluster's most independent coordinates and leaves
// the others at rest, ordered by that coordinate.
std::vector<Mode> calcModes(const StateSpaceModel& model, const VehicleDescription& vehicle,
                            const Eigen::MatrixXd& a);

// Same, for the model's own A.
std::vector<Mode> calcModes(const StateSpaceModel& model, const VehicleDescription& vehicle);

// The modes of any plane's linear model (lateral, 3d): `a` over v = {x_F'; x_F; y} in the model's
// order (LinearModel::calcA(V) or an engine's calcStateMatrix(V)). A lateral mode is named by its
// dominant body and motion ("carbody lateral", "wheelset_11 yaw").
std::vector<Mode> calcModes(const LinearModel& model, const Eigen::MatrixXd& a);

}  // namespace railsim
