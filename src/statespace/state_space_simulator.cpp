#include "statespace/state_space_simulator.h"

#include "analysis/output_channels.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railsim {

StateSpaceSimulator::StateSpaceSimulator(const StateSpaceModel& model,
                                         const VehicleDescription& vehicle, double step_s)
    : model_(model), vehicle_(vehicle), step_s_(step_s) {
  if (!(step_s > 0.0)) throw std::invalid_argument("the state-space step must be > 0");
  const Eigen::MatrixXd& a = model.getA();
  const Eigen::MatrixXd& b = model.getBC();
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(b.cols());

  // Over normalised time sigma = s/h: x' = (A h) x + (B h) w0, w0' = w1, w1' = w2, w2' = w3.
  // Starting from w_j = 1 (others 0) gives w0 = sigma^j / j!, so block j of the exponential's top
  // row is G_j / j!. Every block is O(h), which keeps the small ones accurate.
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 4 * m, n + 4 * m);
  augmented.topLeftCorner(n, n) = a * step_s;
  augmented.block(0, n, n, m) = b * step_s;
  for (int j = 0; j < 3; ++j) augmented.block(n + j * m, n + (j + 1) * m, m, m).setIdentity();
  const Eigen::MatrixXd exponential = augmented.exp();
  const Eigen::MatrixXd phi = exponential.topLeftCorner(n, n);
  Eigen::MatrixXd g[4];
  const double factorial[4] = {1, 1, 2, 6};
  for (int j = 0; j < 4; ++j) g[j] = factorial[j] * exponential.block(0, n + j * m, n, m);

  // Cubic Hermite in sigma: u = u0 + (h u0') sigma + (3(u1-u0) - 2 h u0' - h u1') sigma^2
  //                           + (2(u0-u1) + h u0' + h u1') sigma^3.
  step_map_.resize(n, n + 4 * m);
  step_map_ << phi, g[0] - 3 * g[2] + 2 * g[3], g[1] - 2 * g[2] + g[3], 3 * g[2] - 2 * g[3],
      -g[2] + g[3];
  output_map_ = calcOutputMap();
}

void StateSpaceSimulator::calcInput(const WheelsetExcitation& excitation, double t,
                                    Eigen::Ref<Eigen::VectorXd> u,
                                    Eigen::Ref<Eigen::VectorXd> h_udot) const {
  const int n_c = static_cast<int>(model_.getConstrainedCoordinates().size());
  for (int k = 0; k < n_c; ++k) {
    const WheelsetMotion motion = excitation.calcMotion(k, t);
    u(k) = motion.zdot_m_s;  // u_C = {z_C'; z_C}
    u(n_c + k) = motion.z_m;
    h_udot(k) = step_s_ * motion.zddot_m_s2;
    h_udot(n_c + k) = step_s_ * motion.zdot_m_s;
  }
}

Eigen::MatrixXd StateSpaceSimulator::calcOutputMap() const {
  const int n_f = model_.getNumFree(), n_c = model_.getConstrainedCoordinates().size();
  const int n_v = model_.getNumStates(), n_u = 2 * n_c, n_x = n_c + n_f;
  // Building blocks over p = [v; u; h u'] with u = {z_C'; z_C}.
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n_x, n_v + 2 * n_u);  // {z_C; x_F}
  Eigen::MatrixXd xdot = x, xddot = x;
  x.topRows(n_c).middleCols(n_v + n_c, n_c).setIdentity();
  x.bottomRows(n_f).middleCols(model_.displacementOffset(), n_f).setIdentity();
  xdot.topRows(n_c).middleCols(n_v, n_c).setIdentity();
  xdot.bottomRows(n_f).middleCols(model_.velocityOffset(), n_f).setIdentity();
  xddot.topRows(n_c).middleCols(n_v + n_u, n_c).setIdentity() /= step_s_;
  xddot.bottomRows(n_f).leftCols(n_v) = model_.getA().topRows(n_f);
  xddot.bottomRows(n_f).middleCols(n_v, n_u) = model_.getBC().topRows(n_f);

  const std::vector<SupportPoint> points = findSupportPoints(vehicle_);
  const Eigen::MatrixXd& lambda = model_.getElongationJacobian();
  const int n_e = static_cast<int>(lambda.rows());
  Eigen::MatrixXd map(n_x + n_f + 2 * points.size() + n_e, n_v + 2 * n_u);
  int row = 0;
  map.middleRows(row, n_x) = x, row += n_x;
  map.middleRows(row, n_f) = xddot.bottomRows(n_f), row += n_f;
  for (const SupportPoint& p : points) {
    const Eigen::RowVectorXd j = model_.getEndJacobian(p.element, p.upper);
    map.row(row++) = j * x;
    map.row(row++) = j * xddot;
  }
  int air = 0;
  for (int e = 0; e < n_e; ++e) {
    const SuspensionElement& element = vehicle_.elements[e];
    if (element.kind == ElementKind::kSpringDamper) {
      // A controlled element's damper is an input, not part of its passive force.
      const std::vector<int>& controlled = model_.getControlledElements();
      const bool passive = std::count(controlled.begin(), controlled.end(), e) == 0;
      map.row(row) = -element.stiffness_N_per_m * lambda.row(e) * x;
      if (passive) map.row(row) -= element.damping_N_s_per_m * lambda.row(e) * xdot;
    } else {  // Nishimura: -k dL - k_U (dL - y)
      map.row(row) =
          -(element.stiffness_N_per_m + element.upper_stiffness_N_per_m) * lambda.row(e) * x;
      map(row, model_.airSpringOffset() + air++) += element.upper_stiffness_N_per_m;
    }
    ++row;
  }
  return map;
}

TimeHistory StateSpaceSimulator::simulate(const WheelsetExcitation& excitation,
                                          const SimulationOptions& options) const {
  TimeHistory history;
  simulate(excitation, options, history);
  return history;
}

void StateSpaceSimulator::simulate(const WheelsetExcitation& excitation,
                                   const SimulationOptions& options, TimeHistory& history) const {
  if (std::abs(options.output_interval_s - step_s_) > 1e-12 * step_s_)
    throw std::invalid_argument("the state-space engine samples at its step");
  history.names = makeChannelNames(vehicle_, model_);
  const int m = static_cast<int>(model_.getBC().cols()), n = model_.getNumStates();
  const long steps = std::lround(options.duration_s / step_s_);

  // p = [v; u_k; h u_k'; u_{k+1}; h u_{k+1}']: the step reads all of it, the outputs its head.
  // Each sample goes straight into the history's columns (resized, so their storage is reused).
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n + 4 * m), v_next(n);
  const long channels = output_map_.rows();
  history.columns.resize(channels + 1);
  for (std::vector<double>& column : history.columns) column.resize(steps + 1);
  Eigen::VectorXd sample(channels);
  const auto record = [&](long k) {
    sample.noalias() = output_map_ * p.head(n + 2 * m);
    history.columns[0][k] = k * step_s_;
    for (long c = 0; c < channels; ++c) history.columns[c + 1][k] = sample(c);
  };
  calcInput(excitation, 0.0, p.segment(n, m), p.segment(n + m, m));
  record(0);
  for (long k = 1; k <= steps; ++k) {
    calcInput(excitation, k * step_s_, p.segment(n + 2 * m, m), p.segment(n + 3 * m, m));
    v_next.noalias() = step_map_ * p;
    p.head(n) = v_next;
    p.segment(n, 2 * m) = p.tail(2 * m);
    record(k);
  }
}

}  // namespace railsim
