// The linear model of a vehicle in any of its planes (issue 20), assembled from a VehicleLayout:
// its bodies' motions give M, its elements' linear components K and C, their internal states
// (the air springs') Q_y, N1, N2, N3, the weight forces (run/static_loads.h) their levers'
// stiffness K += f Z roll^T roll (and pitch^T pitch with WeightTerms::kAll), and in the lateral
// plane the wheelsets' contact C_c / V and K_c (Wickens' linear wheelset with conical wheels,
// each wheelset at its wheels' static loads; per wheel f11, f22, f23, f33, rows y_w and psi_w):
//   F_y = -2 f22 (y_w'/V - psi_w) - 2 f23 psi_w'/V - k_g (y_w - y_a)
//   M_z = -2 f11 l0 (l0 psi_w'/V + lambda (y_w - y_a) / r0) + 2 f23 (y_w'/V - psi_w)
//         - 2 f33 psi_w'/V
// (the spin terms f23, f33 are zero unless the wheelset's spin is on; the alignment y_a replaces
// y_w by y_w - y_a in the gravitational and rolling-radius terms, the lateral creepage being
// relative to the rail and its tangent, where y_a' cancels; the cross-level angle phi_c is the
// wheelset's imposed roll, which the elements attached to it feel through their rows):
//
//   M x'' + (C + C_c / V) x' + (K + K_c) x = Q_y y + Q_u u_F + Q_a y_a
//   N1 y' + N2 x + N3 y = 0
//   v' = A(V) v + B u + B_F u_F,  v = {x_F'; x_F; y},  u = {x_C'; x_C; y_a}
//
// x = {x_C; x_F} as the layout orders it (x_C: the wheelsets' bounce and/or roll imposed by the
// track); y_a the track's alignment under each wheelset (the lateral plane; a column per
// wheelset of getWheelsets()); u_F the force of each semi-active damper of the run on its
// element's upper end along the element's vertical direction. In the vertical plane this is the
// thesis's model (statespace/state_space_model.h) and in the lateral plane issue 13's; in 3d
// both at once, which for a vehicle symmetric about its
// centre plane fall apart into the two.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "model/wheel_rail_contact.h"
#include "run/vehicle_layout.h"

namespace railsim {

class LinearModel {
 public:
  // Throws std::invalid_argument for a layout whose constrained and free coordinates are coupled
  // through inertia (none that VehicleLayout builds).
  explicit LinearModel(const VehicleLayout& layout);

  const VehicleLayout& getLayout() const { return layout_; }
  int getNumFree() const { return layout_.getNumFree(); }
  int getNumInternalStates() const { return static_cast<int>(layout_.getInternalStates().size()); }
  int getNumStates() const { return 2 * getNumFree() + getNumInternalStates(); }
  int getNumInputs() const;  // 2 n_C + the wheelsets in contact (the lateral plane)
  bool hasContact() const { return !contacts_.empty(); }

  // Over the whole x = {x_C; x_F}.
  const Eigen::MatrixXd& getMassMatrix() const { return mass_; }
  const Eigen::MatrixXd& getDampingMatrix() const { return damping_; }
  const Eigen::MatrixXd& getStiffnessMatrix() const { return stiffness_; }
  // C_c at V = 1 m/s (it scales with 1 / V) and K_c; zero without the lateral plane.
  const Eigen::MatrixXd& getContactDamping() const { return contact_damping_; }
  const Eigen::MatrixXd& getContactStiffness() const { return contact_stiffness_; }
  // Per wheelset of the layout in the lateral plane, the contact's coefficients used.
  const std::vector<ContactCoefficients>& getContacts() const { return contacts_; }

  // A(V) and B(V). The speed matters only with the contact; there it must be positive and
  // finite (std::invalid_argument otherwise).
  Eigen::MatrixXd calcA(double speed_m_s) const;
  Eigen::MatrixXd calcB(double speed_m_s) const;
  // One column per semi-active damper of the run, in the layout's order.
  Eigen::MatrixXd calcBF() const;

 private:
  void assembleInertia();
  void assembleComponents();
  void assembleWeight();
  void assembleContact();
  Eigen::MatrixXd solveMass(const Eigen::MatrixXd& free_rows) const;
  // C + C_c / V and K + K_c over the whole x (the suspension's alone without contact).
  std::pair<Eigen::MatrixXd, Eigen::MatrixXd> calcMatricesAtSpeed(double speed_m_s) const;

  VehicleLayout layout_;
  std::vector<ContactCoefficients> contacts_;
  Eigen::MatrixXd mass_, damping_, stiffness_, contact_damping_, contact_stiffness_;
  Eigen::MatrixXd q_y_, q_u_, q_a_;  // over x: internal states, dampers, alignments
  Eigen::MatrixXd n1_, n2_, n3_;
  Eigen::LDLT<Eigen::MatrixXd> free_mass_;
};

}  // namespace railsim
