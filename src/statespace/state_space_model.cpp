#include "statespace/state_space_model.h"

#include <algorithm>
#include <stdexcept>

#include "run/element_components.h"
#include "statespace/modal_matrices.h"
#include "statespace/second_order.h"

namespace railsim {

StateSpaceModel::StateSpaceModel(const VehicleDescription& vehicle,
                                 const std::vector<int>& controlled_elements)
    : layout_(vehicle), controlled_(controlled_elements) {
  validateControlled();
  assemble();
  buildStateMatrices();
}

StateSpaceModel::StateSpaceModel(const VehicleLayout& layout)
    : layout_(layout), controlled_(layout.getControlledElements()) {
  validateControlled();
  assemble();
  buildStateMatrices();
}

void StateSpaceModel::validateControlled() const {
  const VehicleDescription& vehicle = layout_.getVehicle();
  requireLinearElements(vehicle, "the state-space model");
  for (int e : controlled_) {
    if (e < 0 || e >= static_cast<int>(vehicle.elements.size()))
      throw std::invalid_argument("controlled element index out of range");
    if (vehicle.elements[e].kind != ElementKind::kSpringDamper)
      throw std::invalid_argument("only a spring-damper element can be controlled, not \"" +
                                  vehicle.elements[e].name + "\"");
  }
}

Eigen::RowVectorXd StateSpaceModel::calcPointJacobian(const BodyPoint& point) const {
  const int n_x = layout_.getNumConstrained() + layout_.getNumFree();
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n_x);
  row(layout_.getBounceIndex(point.body)) = 1.0;
  if (layout_.getPitchIndex(point.body) >= 0)
    row(layout_.getPitchIndex(point.body)) = point.offset_from_com_m[0];
  for (size_t i = 0; i < point.mode_shapes.size(); ++i)
    row(layout_.getBendingIndex(point.flexible, static_cast<int>(i))) = point.mode_shapes[i];
  return row;
}

void StateSpaceModel::assemble() {
  const VehicleDescription& vehicle = layout_.getVehicle();
  const int n_x = layout_.getNumConstrained() + layout_.getNumFree();
  const int n_elements = static_cast<int>(vehicle.elements.size());
  for (int e = 0; e < n_elements; ++e)
    if (vehicle.elements[e].kind == ElementKind::kNishimuraAirSpring) air_springs_.push_back(e);
  const int n_y = getNumAirSpringStates();
  const int n_u = static_cast<int>(controlled_.size());

  mass_ = Eigen::MatrixXd::Zero(n_x, n_x);
  damping_ = Eigen::MatrixXd::Zero(n_x, n_x);
  stiffness_ = Eigen::MatrixXd::Zero(n_x, n_x);
  q_y_ = Eigen::MatrixXd::Zero(n_x, n_y);
  q_u_ = Eigen::MatrixXd::Zero(n_x, n_u);
  n1_ = Eigen::MatrixXd::Zero(n_y, n_y);
  n2_ = Eigen::MatrixXd::Zero(n_y, n_x);
  n3_ = Eigen::MatrixXd::Zero(n_y, n_y);
  elongation_jacobian_ = Eigen::MatrixXd::Zero(n_elements, n_x);
  end_jacobians_ = Eigen::MatrixXd::Zero(2 * n_elements, n_x);

  // Rigid-body inertia M_d (3.3.4); wheelsets carry none, their motion is imposed.
  for (size_t b = 0; b < vehicle.bodies.size(); ++b) {
    if (vehicle.bodies[b].role != BodyRole::kFree) continue;
    const int z = layout_.getBounceIndex(b), theta = layout_.getPitchIndex(b);
    mass_(z, z) = vehicle.bodies[b].mass_kg;
    mass_(theta, theta) = vehicle.bodies[b].pitch_inertia_kg_m2;
  }
  addModalMatrices(layout_, mass_, damping_, stiffness_);  // M_m, K_m, R_m (3.1.6-3.1.9)

  // Elements: ends' virtual displacements Lambda_ds = [J_upper; J_lower], elongation
  // Lambda = J_upper - J_lower, and the split of an element force onto its two ends
  // Lambda_Ff = [1; -1] (force on the upper end and its reaction on the lower one).
  Eigen::Vector2d lambda_ff(1.0, -1.0);
  for (int e = 0; e < n_elements; ++e) {
    const SuspensionElement& element = vehicle.elements[e];
    Eigen::MatrixXd lambda_ds(2, n_x);
    lambda_ds.row(0) = calcPointJacobian(layout_.getEnd(e, true));
    lambda_ds.row(1) = calcPointJacobian(layout_.getEnd(e, false));
    end_jacobians_.middleRows(2 * e, 2) = lambda_ds;
    const Eigen::RowVectorXd lambda = lambda_ds.row(0) - lambda_ds.row(1);
    elongation_jacobian_.row(e) = lambda;
    const Eigen::MatrixXd ltl = lambda.transpose() * lambda;
    // Generalised force of a unit upper-end force: Lambda_ds^T Lambda_Ff (3.3.15, 3.4.9).
    const Eigen::VectorXd unit_force_q = lambda_ds.transpose() * lambda_ff;

    stiffness_ += element.stiffness_N_per_m * ltl;  // K_I, K_II (3.2.3, 3.2.6)
    switch (element.kind) {
      case ElementKind::kSpringDamper: {
        const auto it = std::find(controlled_.begin(), controlled_.end(), e);
        if (it == controlled_.end())
          damping_ += element.damping_N_s_per_m * ltl;  // R_I, R_II (3.2.4, 3.2.7)
        else
          q_u_.col(it - controlled_.begin()) = unit_force_q;
        continue;
      }
      case ElementKind::kNishimuraAirSpring:
        break;
      case ElementKind::kNonlinear:  // refused in validateControlled
        throw std::logic_error("a nonlinear element in the state-space model");
    }
    // Nishimura: the upper spring's force -k_U (Lambda x - y) on the upper end gives
    // Q_x = -k_U Lambda_ds^T Lambda_Ff Lambda and Q_y = +k_U Lambda_ds^T Lambda_Ff; K = K_1 - Q_x.
    const int k = static_cast<int>(std::find(air_springs_.begin(), air_springs_.end(), e) -
                                   air_springs_.begin());
    const double k_u = element.upper_stiffness_N_per_m;
    stiffness_ += k_u * unit_force_q * lambda;
    q_y_.col(k) = k_u * unit_force_q;
    // Continuity at the internal node (3.4.4): c y' + k_L y = k_U (Lambda x - y).
    n1_(k, k) = element.damping_N_s_per_m;
    n2_.row(k) = -k_u * lambda;
    n3_(k, k) = k_u + element.lower_stiffness_N_per_m;
  }
}

void StateSpaceModel::buildStateMatrices() {
  const int n_f = getNumFree();
  const int n_c = layout_.getNumConstrained();
  const int n_y = getNumAirSpringStates();
  const int n_u = static_cast<int>(controlled_.size());
  const int n_v = getNumStates();

  // Partitioning (3.3.5): the F rows; M_FC is zero because wheelsets carry no inertia.
  const Eigen::MatrixXd m_ff = mass_.bottomRightCorner(n_f, n_f);
  const Eigen::MatrixXd r_ff = damping_.bottomRightCorner(n_f, n_f);
  const Eigen::MatrixXd k_ff = stiffness_.bottomRightCorner(n_f, n_f);
  const Eigen::MatrixXd r_fc = damping_.bottomLeftCorner(n_f, n_c);
  const Eigen::MatrixXd k_fc = stiffness_.bottomLeftCorner(n_f, n_c);
  const Eigen::LDLT<Eigen::MatrixXd> m_ff_inv(m_ff);

  // The F partition of the air springs' blocks only when there are air springs: a block of an
  // empty matrix offsets a null pointer (UBSan, the fuzz target on a vehicle without them).
  const Eigen::MatrixXd q_y_f =
      n_y > 0 ? Eigen::MatrixXd(q_y_.bottomRows(n_f)) : Eigen::MatrixXd::Zero(n_f, 0);
  const Eigen::MatrixXd n2_f =
      n_y > 0 ? Eigen::MatrixXd(n2_.rightCols(n_f)) : Eigen::MatrixXd::Zero(0, n_f);
  a_ = assembleSecondOrderA(m_ff_inv, r_ff, k_ff, q_y_f, n1_, n2_f, n3_);

  b_c_ = Eigen::MatrixXd::Zero(n_v, 2 * n_c);
  if (n_c > 0) {  // a vehicle without wheelsets has no input (and Eigen no empty solve)
    b_c_.block(0, 0, n_f, n_c) = -m_ff_inv.solve(r_fc);
    b_c_.block(0, n_c, n_f, n_c) = -m_ff_inv.solve(k_fc);
  }
  // An air spring on a wheelset (never in the thesis's vehicles) is driven by z_C directly.
  if (n_y > 0) b_c_.block(2 * n_f, n_c, n_y, n_c) = -n1_.inverse() * n2_.leftCols(n_c);

  b_f_ = Eigen::MatrixXd::Zero(n_v, n_u);
  if (n_u > 0) b_f_.topRows(n_f) = m_ff_inv.solve(q_u_.bottomRows(n_f));
}

}  // namespace railsim
