#include "statespace/state_space_simulator.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace railsim {

StateSpaceSimulator::StateSpaceSimulator(const StateSpaceModel& model,
                                         const VehicleDescription& vehicle, double step_s)
    : model_(model),
      vehicle_(vehicle),
      step_s_(step_s),
      support_points_(findSupportPoints(vehicle)) {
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
  phi_ = exponential.topLeftCorner(n, n);
  Eigen::MatrixXd g[4];
  const double factorial[4] = {1, 1, 2, 6};
  for (int j = 0; j < 4; ++j) g[j] = factorial[j] * exponential.block(0, n + j * m, n, m);

  // Cubic Hermite in sigma: u = u0 + (h u0') sigma + (3(u1-u0) - 2 h u0' - h u1') sigma^2
  //                           + (2(u0-u1) + h u0' + h u1') sigma^3.
  gamma_.resize(n, 4 * m);
  gamma_.middleCols(0, m) = g[0] - 3 * g[2] + 2 * g[3];
  gamma_.middleCols(m, m) = g[1] - 2 * g[2] + g[3];
  gamma_.middleCols(2 * m, m) = 3 * g[2] - 2 * g[3];
  gamma_.middleCols(3 * m, m) = -g[2] + g[3];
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

TimeHistory StateSpaceSimulator::simulate(const WheelsetExcitation& excitation,
                                          const SimulationOptions& options) const {
  if (std::abs(options.output_interval_s - step_s_) > 1e-12 * step_s_)
    throw std::invalid_argument("the state-space engine samples at its step");
  TimeHistory history;
  history.names = makeChannelNames(vehicle_, model_);
  const int m = static_cast<int>(model_.getBC().cols());
  const long steps = std::lround(options.duration_s / step_s_);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model_.getNumStates());
  Eigen::VectorXd w(4 * m);
  calcInput(excitation, 0.0, w.segment(0, m), w.segment(m, m));
  record(v, excitation, 0.0, history);
  for (long k = 1; k <= steps; ++k) {
    const double t = k * step_s_;
    calcInput(excitation, t, w.segment(2 * m, m), w.segment(3 * m, m));
    v = step(v, w);
    w.head(2 * m) = w.tail(2 * m);
    record(v, excitation, t, history);
  }
  return history;
}

void StateSpaceSimulator::record(const Eigen::VectorXd& v, const WheelsetExcitation& excitation,
                                 double t, TimeHistory& history) const {
  const int n_f = model_.getNumFree(), n_c = model_.getConstrainedCoordinates().size();
  Eigen::VectorXd u(2 * n_c), unused(2 * n_c);
  calcInput(excitation, t, u, unused);
  const Eigen::VectorXd vdot = model_.getA() * v + model_.getBC() * u;

  // Full coordinates x = {z_C; x_F} with their rates and accelerations.
  Eigen::VectorXd x(n_c + n_f), xdot(n_c + n_f), xddot(n_c + n_f);
  for (int k = 0; k < n_c; ++k) {
    const WheelsetMotion motion = excitation.calcMotion(k, t);
    x(k) = motion.z_m, xdot(k) = motion.zdot_m_s, xddot(k) = motion.zddot_m_s2;
  }
  x.tail(n_f) = v.segment(model_.displacementOffset(), n_f);
  xdot.tail(n_f) = v.segment(model_.velocityOffset(), n_f);
  xddot.tail(n_f) = vdot.segment(model_.velocityOffset(), n_f);

  std::vector<double> sample = {t};
  for (int k = 0; k < n_c; ++k) sample.push_back(x(k));
  for (int k = 0; k < n_f; ++k) sample.push_back(x(n_c + k));
  for (int k = 0; k < n_f; ++k) sample.push_back(xddot(n_c + k));
  for (const SupportPoint& p : support_points_) {
    const Eigen::RowVectorXd j = model_.getEndJacobian(p.element, p.upper);
    sample.push_back(j.dot(x));
    sample.push_back(j.dot(xddot));
  }
  const Eigen::MatrixXd& lambda = model_.getElongationJacobian();
  int air = 0;
  for (size_t e = 0; e < vehicle_.elements.size(); ++e) {
    const SuspensionElement& element = vehicle_.elements[e];
    const double dl = lambda.row(e).dot(x), dl_rate = lambda.row(e).dot(xdot);
    if (element.kind == ElementKind::kSpringDamper) {
      sample.push_back(-element.stiffness_N_per_m * dl - element.damping_N_s_per_m * dl_rate);
    } else {
      const double y = v(model_.airSpringOffset() + air++);
      sample.push_back(-element.stiffness_N_per_m * dl -
                       element.upper_stiffness_N_per_m * (dl - y));
    }
  }
  history.appendSample(sample);
}

}  // namespace railsim
