#include "statespace/linear_model.h"

#include <stdexcept>
#include <string>

#include "run/element_components.h"
#include "statespace/modal_matrices.h"
#include "statespace/second_order.h"

namespace railsim {
namespace {

Eigen::RowVectorXd toRow(const std::vector<double>& row) {
  return Eigen::Map<const Eigen::RowVectorXd>(row.data(), static_cast<Eigen::Index>(row.size()));
}

Eigen::MatrixXd outer(const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b) {
  return a.transpose() * b;
}

// A block that may be empty: Eigen's block of an empty matrix offsets a null pointer (UBSan).
Eigen::MatrixXd getBlock(const Eigen::MatrixXd& m, Eigen::Index row, Eigen::Index col,
                         Eigen::Index rows, Eigen::Index cols) {
  if (rows == 0 || cols == 0) return Eigen::MatrixXd::Zero(rows, cols);
  return m.block(row, col, rows, cols);
}

}  // namespace

LinearModel::LinearModel(const VehicleLayout& layout) : layout_(layout) {
  requireLinearElements(layout_.getVehicle(), "the linear model");
  assembleInertia();
  assembleComponents();
  assembleWeight();
  assembleContact();
  const int n_c = layout_.getNumConstrained(), n_f = getNumFree();
  if (!getBlock(mass_, n_c, 0, n_f, n_c).isZero(0.0))
    throw std::invalid_argument("the linear model's free coordinates carry the inertia of "
                                "constrained ones");
  free_mass_.compute(getBlock(mass_, n_c, n_c, n_f, n_f));
}

int LinearModel::getNumInputs() const {
  return 2 * layout_.getNumConstrained() + static_cast<int>(q_a_.cols());
}

void LinearModel::assembleInertia() {
  const VehicleDescription& v = layout_.getVehicle();
  const int n = layout_.getNumCoordinates();
  mass_ = Eigen::MatrixXd::Zero(n, n);
  damping_ = Eigen::MatrixXd::Zero(n, n);
  stiffness_ = Eigen::MatrixXd::Zero(n, n);
  // Every body through its motion's rows (a welded body adds to its host, parallel axes and all;
  // a wheelset's imposed bounce and roll land in the constrained block, which no equation uses).
  for (size_t b = 0; b < v.bodies.size(); ++b) {
    const Body& body = v.bodies[b];
    if (body.role == BodyRole::kGround) continue;
    const BodyMotion& m = layout_.getMotion(static_cast<int>(b));
    const Eigen::RowVectorXd y = toRow(m.y), z = toRow(m.z), roll = toRow(m.roll),
                             pitch = toRow(m.pitch), yaw = toRow(m.yaw);
    mass_ += body.mass_kg * (outer(y, y) + outer(z, z)) + body.roll_inertia_kg_m2 * outer(roll, roll) +
             body.pitch_inertia_kg_m2 * outer(pitch, pitch) +
             body.yaw_inertia_kg_m2 * outer(yaw, yaw);
  }
  // Modal matrices M_m, K_m, R_m (3.1.6-3.1.9) on the bending coordinates.
  if (hasVerticalMotion(layout_.getPlane())) addModalMatrices(layout_, mass_, damping_, stiffness_);
}

void LinearModel::assembleComponents() {
  const int n = layout_.getNumCoordinates(), n_y = getNumInternalStates();
  const int n_u = static_cast<int>(layout_.getSemiActiveDampers().size());
  q_y_ = Eigen::MatrixXd::Zero(n, n_y);
  q_u_ = Eigen::MatrixXd::Zero(n, n_u);
  n1_ = Eigen::MatrixXd::Zero(n_y, n_y);
  n2_ = Eigen::MatrixXd::Zero(n_y, n);
  n3_ = Eigen::MatrixXd::Zero(n_y, n_y);
  for (const LinearComponent& c : layout_.getComponents()) {
    const Eigen::RowVectorXd row = toRow(c.row);
    // K_I, K_II, R_I, R_II (3.2.3-3.2.7): a force -k dL - c dL' on the upper end along the row.
    stiffness_ += c.stiffness * outer(row, row);
    damping_ += c.damping * outer(row, row);
    if (c.damper >= 0) q_u_.col(c.damper) += row.transpose();  // u_F on the upper end (3.3.15)
    if (c.internal_state < 0) continue;
    // The upper spring's force -k_U (row x - y): Q_x = -k_U row^T row, Q_y = k_U row^T (3.4.9);
    // the node's continuity c y' + k_L y = k_U (row x - y) (3.4.4).
    const InternalState& s = layout_.getInternalStates()[c.internal_state];
    const int k = c.internal_state;
    stiffness_ += s.upper_stiffness * outer(row, row);
    q_y_.col(k) = s.upper_stiffness * row.transpose();
    n1_(k, k) = s.damping;
    n2_.row(k) = -s.upper_stiffness * row;
    n3_(k, k) = s.upper_stiffness + s.lower_stiffness;
  }
}

void LinearModel::assembleWeight() {
  // K += f Z (roll^T roll [+ pitch^T pitch]) per weight force (run/static_loads.h), Z its height.
  const VehicleDescription& v = layout_.getVehicle();
  const bool pitch = layout_.getWeightTerms() == WeightTerms::kAll;
  for (const WeightForce& f : layout_.getWeightForces()) {
    const BodyMotion& m = layout_.getMotion(f.body);
    const double lever = f.force_N * (v.bodies[f.body].com_position_m[2] + f.offset_from_com_m[2]);
    const Eigen::RowVectorXd roll = toRow(m.roll), nose = toRow(m.pitch);
    stiffness_ += lever * outer(roll, roll);
    if (pitch) stiffness_ += lever * outer(nose, nose);
  }
}

void LinearModel::assembleContact() {
  const VehicleDescription& v = layout_.getVehicle();
  const int n = layout_.getNumCoordinates();
  contact_damping_ = Eigen::MatrixXd::Zero(n, n);
  contact_stiffness_ = Eigen::MatrixXd::Zero(n, n);
  if (!hasLateralMotion(layout_.getPlane())) {
    q_a_ = Eigen::MatrixXd::Zero(n, 0);
    return;
  }
  q_a_ = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(layout_.getWheelsets().size()));
  for (int w : layout_.getWheelsets()) {
    const WheelRailContact& contact = v.bodies[w].contact;
    const ContactCoefficients c = layout_.calcContact(w);
    contacts_.push_back(c);
    // At the wheelset's centre: its lever to rail level, r0, acts on a roll the rails hold (the
    // imposed cross-level, or a frame's that stands on welded wheelsets; docs/validation.md).
    const Eigen::RowVectorXd y = toRow(layout_.getMotion(w).y);
    const Eigen::RowVectorXd yaw = toRow(layout_.getMotion(w).yaw);
    const double l0 = contact.contact_half_distance_m;
    const double rolling = 2 * c.f11_N * l0 * contact.conicity / contact.rolling_radius_m;
    contact_damping_ += 2 * c.f22_N * outer(y, y) + 2 * c.f23_N_m * (outer(y, yaw) - outer(yaw, y)) +
                        2 * (c.f11_N * l0 * l0 + c.f33_N_m2) * outer(yaw, yaw);
    contact_stiffness_ += -2 * c.f22_N * outer(y, yaw) +
                          c.gravitational_stiffness_N_m * outer(y, y) + rolling * outer(yaw, y) +
                          2 * c.f23_N_m * outer(yaw, yaw);
    // The alignment y_a acts where y_w does in the gravitational and rolling-radius terms
    // (linear_model.h).
    q_a_.col(static_cast<Eigen::Index>(contacts_.size()) - 1) =
        (c.gravitational_stiffness_N_m * y + rolling * yaw).transpose();
  }
}

Eigen::MatrixXd LinearModel::solveMass(const Eigen::MatrixXd& free_rows) const {
  if (free_rows.size() == 0) return free_rows;
  return free_mass_.solve(free_rows);
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> LinearModel::calcMatricesAtSpeed(
    double speed_m_s) const {
  if (!hasContact()) return {damping_, stiffness_};
  requireLateralSpeed(speed_m_s);
  return {damping_ + contact_damping_ / speed_m_s, stiffness_ + contact_stiffness_};
}

Eigen::MatrixXd LinearModel::calcA(double speed_m_s) const {
  const int n_c = layout_.getNumConstrained(), n_f = getNumFree(), n_y = getNumInternalStates();
  const auto [c, k] = calcMatricesAtSpeed(speed_m_s);
  return assembleSecondOrderA(free_mass_, getBlock(c, n_c, n_c, n_f, n_f),
                              getBlock(k, n_c, n_c, n_f, n_f), getBlock(q_y_, n_c, 0, n_f, n_y),
                              n1_, getBlock(n2_, 0, n_c, n_y, n_f), n3_);
}

Eigen::MatrixXd LinearModel::calcB(double speed_m_s) const {
  const int n_c = layout_.getNumConstrained(), n_f = getNumFree(), n_y = getNumInternalStates();
  const int n_a = static_cast<int>(q_a_.cols());
  const auto [c, k] = calcMatricesAtSpeed(speed_m_s);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(getNumStates(), getNumInputs());
  if (n_c > 0) {
    b.block(0, 0, n_f, n_c) = -solveMass(getBlock(c, n_c, 0, n_f, n_c));
    b.block(0, n_c, n_f, n_c) = -solveMass(getBlock(k, n_c, 0, n_f, n_c));
    // An internal state on a wheelset's element is driven by x_C directly.
    if (n_y > 0) b.block(2 * n_f, n_c, n_y, n_c) = -n1_.inverse() * n2_.leftCols(n_c);
  }
  if (n_a > 0) b.block(0, 2 * n_c, n_f, n_a) = solveMass(getBlock(q_a_, n_c, 0, n_f, n_a));
  return b;
}

Eigen::MatrixXd LinearModel::calcBF() const {
  const int n_c = layout_.getNumConstrained(), n_f = getNumFree();
  const int n_u = static_cast<int>(q_u_.cols());
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(getNumStates(), n_u);
  if (n_u > 0) b.topRows(n_f) = solveMass(getBlock(q_u_, n_c, 0, n_f, n_u));
  return b;
}

}  // namespace railsim
