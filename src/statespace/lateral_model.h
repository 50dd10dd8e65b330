// The hand-assembled linear lateral model (issue 13), from a LateralLayout with the vertical
// model's steps: rows of the element ends over q, M, C, K, and the state matrix.
//
//   M q'' + (C_s + C_c / V) q' + (K_s + K_c) q - Q_y y = 0,  N1 y' + N2 q + N3 y = 0
//   v' = A(V) v,  v = {q'; q; y}
//
// Suspension (per element, the pair's totals; rows as differences upper - lower):
//   lateral     k_y, c_y on  y + dx psi - dz phi
//   longitudinal k_x, c_x on half_spacing * psi (the pair's opposite strokes resist yaw)
//   vertical    k, c on half_spacing * phi (roll); a Nishimura air spring with its state y
//   roll_stiffness on phi (anti-roll bar)
// Contact, per wheelset (rows y_w, psi_w), per wheel f11, f22, f23, f33, speed V:
//   F_y = -2 f22 (y_w'/V - psi_w) - 2 f23 psi_w'/V - k_g y_w
//   M_z = -2 f11 l0 (l0 psi_w'/V + lambda y_w / r0) + 2 f23 (y_w'/V - psi_w) - 2 f33 psi_w'/V
// (Wickens' linear wheelset with conical wheels: the spin terms are those of the yaw rate and
// the lateral creepage; f23 = f33 = 0 unless the wheelset's spin is on. Since issue 20 the
// weight's roll terms are in K: linear_model.h.)
//
// The track's irregularity (per wheelset): the alignment y_a replaces y_w by y_w - y_a in the
// gravitational and rolling-radius terms (the lateral creepage is that relative to the rail and
// its tangent, where y_a' cancels); the cross-level angle phi_c is the wheelset's imposed roll,
// which the elements attached to it feel (their rows over phi_c, from the layout):
//   v' = A(V) v + B u,  u = {phi_c'; phi_c; y_a}, one entry of each per wheelset.
//
// Since issue 20 this is the lateral plane of the one linear model (statespace/linear_model.h,
// VehicleLayout with Plane::kLateral), kept behind LateralLayout's interface for the lateral
// engines until they move to the one Engine interface.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "model/wheel_rail_contact.h"
#include "run/lateral_layout.h"
#include "statespace/linear_model.h"

namespace railsim {

class LateralStateSpaceModel {
 public:
  explicit LateralStateSpaceModel(const LateralLayout& layout);

  const LateralLayout& getLayout() const { return layout_; }
  const LinearModel& getLinearModel() const { return model_; }
  int getNumCoordinates() const { return layout_.getNumCoordinates(); }
  int getNumAirSpringStates() const { return model_.getNumInternalStates(); }
  int getNumStates() const { return 2 * getNumCoordinates() + getNumAirSpringStates(); }
  // Per wheelset of the layout, the coefficients used.
  const std::vector<ContactCoefficients>& getContacts() const { return model_.getContacts(); }

  // A(V). Throws std::invalid_argument for a speed that is not positive and finite.
  Eigen::MatrixXd calcA(double speed_m_s) const { return model_.calcA(speed_m_s); }
  // B over u = {phi_c'; phi_c; y_a} (3 columns per wheelset of the layout, in that order of
  // blocks; a welded wheelset's cross-level columns are zero); it does not depend on the speed.
  Eigen::MatrixXd calcB() const;

 private:
  LateralLayout layout_;
  LinearModel model_;
};

}  // namespace railsim
