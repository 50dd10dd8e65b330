#include "statespace/controlled_simulator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/semi_active_damper.h"
#include "statespace/discretisation.h"
#include "statespace/linear_simulator.h"
#include "statespace/output_map.h"

namespace railsim {
namespace {

// LU with partial pivoting of a small dense matrix, in place, without allocating once built.
class SmallLu {
 public:
  explicit SmallLu(int n) : n_(n), a_(n * n), pivot_(n) {}
  double& at(int row, int col) { return a_[row * n_ + col]; }
  void factor() {
    for (int k = 0; k < n_; ++k) {
      int best = k;
      for (int r = k + 1; r < n_; ++r)
        if (std::abs(at(r, k)) > std::abs(at(best, k))) best = r;
      pivot_[k] = best;
      if (best != k)
        for (int c = 0; c < n_; ++c) std::swap(at(k, c), at(best, c));
      const double inverse = 1.0 / at(k, k);
      for (int r = k + 1; r < n_; ++r) {
        const double factor = at(r, k) *= inverse;
        for (int c = k + 1; c < n_; ++c) at(r, c) -= factor * at(k, c);
      }
    }
  }
  // b := A^-1 b. The row exchanges were applied to whole rows: all of them first, then L and U.
  // (Raw pointers: this build keeps Eigen's index checks, see CMakeLists.txt on NDEBUG.)
  void solve(Eigen::VectorXd& vector) {
    double* b = vector.data();
    const double* a = a_.data();
    for (int k = 0; k < n_; ++k) std::swap(b[k], b[pivot_[k]]);
    for (int k = 0; k < n_; ++k)
      for (int r = k + 1; r < n_; ++r) b[r] -= a[r * n_ + k] * b[k];
    for (int k = n_ - 1; k >= 0; --k) {
      for (int c = k + 1; c < n_; ++c) b[k] -= a[k * n_ + c] * b[c];
      b[k] /= a[k * n_ + k];
    }
  }

 private:
  int n_;
  std::vector<double> a_;
  std::vector<int> pivot_;
};

}  // namespace

ControlledPlant makeControlledPlant(const StateSpaceModel& model, double step_s) {
  ControlledPlant plant;
  plant.layout = &model.getLayout();
  plant.a = model.getA();
  plant.b = model.getBC();
  plant.b_f = model.getBF();
  plant.outputs = calcOutputMap(model, step_s);
  const std::vector<int>& elements = model.getControlledElements();
  const int d = static_cast<int>(elements.size()), n_x = model.getLayout().getNumCoordinates();
  plant.elongation.resize(d, n_x), plant.upper.resize(d, n_x), plant.lower.resize(d, n_x);
  for (int j = 0; j < d; ++j) {
    plant.elongation.row(j) = model.getElongationJacobian().row(elements[j]);
    plant.upper.row(j) = model.getEndJacobian(elements[j], true);
    plant.lower.row(j) = model.getEndJacobian(elements[j], false);
  }
  return plant;
}

ControlledPlant makeControlledPlant(const LinearModel& model, double speed_m_s, double step_s) {
  const VehicleLayout& layout = model.getLayout();
  ControlledPlant plant;
  plant.layout = &layout;
  plant.a = model.calcA(speed_m_s);
  plant.b = model.calcB(speed_m_s);
  plant.b_f = model.calcBF();
  plant.outputs = calcLinearOutputMap(model, speed_m_s, step_s);
  const int d = static_cast<int>(layout.getSemiActiveDampers().size());
  const int n_x = layout.getNumCoordinates();
  const auto toRow = [](const std::vector<double>& row) {
    return Eigen::Map<const Eigen::RowVectorXd>(row.data(), static_cast<Eigen::Index>(row.size()));
  };
  plant.elongation = Eigen::MatrixXd::Zero(d, n_x);
  plant.upper.resize(d, n_x), plant.lower.resize(d, n_x);
  for (const LinearComponent& c : layout.getComponents())
    if (c.damper >= 0) plant.elongation.row(c.damper) = toRow(c.row);
  const std::vector<int> elements = layout.getControlledElements();
  for (int j = 0; j < d; ++j) {  // the ends along the damper's direction
    const SemiActiveDamper& damper =
        layout.getVehicle().semi_active_dampers[layout.getSemiActiveDampers()[j]];
    const int axis = damper.direction == DamperDirection::kLateral ? 1 : 2;
    plant.upper.row(j) = toRow(layout.getEnd(elements[j], true).jacobian[axis]);
    plant.lower.row(j) = toRow(layout.getEnd(elements[j], false).jacobian[axis]);
  }
  return plant;
}

ControlledStateMatrices calcControlledStateMatrices(const ControlledPlant& plant,
                                                    const std::vector<double>& time_constants_s) {
  const int n = static_cast<int>(plant.a.rows()), d = static_cast<int>(plant.b_f.cols());
  if (static_cast<int>(time_constants_s.size()) != d)
    throw std::invalid_argument("one time constant per controlled element expected");
  ControlledStateMatrices m;
  m.a = Eigen::MatrixXd::Zero(n + d, n + d);
  m.a.topLeftCorner(n, n) = plant.a;
  m.b_c = Eigen::MatrixXd::Zero(n + d, plant.b.cols());
  m.b_c.topRows(n) = plant.b;
  m.b_i = Eigen::MatrixXd::Zero(n + d, d);
  m.b_f = Eigen::MatrixXd::Zero(n + d, d);
  m.b_f.topRows(n) = plant.b_f;
  for (int j = 0; j < d; ++j) {
    m.a(n + j, n + j) = -1.0 / time_constants_s[j];  // D (4.2.3)
    m.b_i(n + j, j) = 1.0 / time_constants_s[j];     // D_R
  }
  return m;
}

ControlledStateSpaceSimulator::ControlledStateSpaceSimulator(const ControlledPlant& plant,
                                                             const SampledControl& control,
                                                             double output_interval_s, int substeps)
    : plant_(plant),
      output_interval_s_(output_interval_s),
      step_s_(output_interval_s / substeps),
      substeps_(substeps) {
  if (!(output_interval_s > 0.0) || substeps < 1)
    throw std::invalid_argument("the state-space step must be > 0");
  const double step_s = step_s_;
  n_v_ = static_cast<int>(plant.a.rows());
  n_d_ = static_cast<int>(plant.b_f.cols());
  n_c_ = plant.layout->getNumConstrained();
  n_u_ = static_cast<int>(plant.b.cols());
  if (n_d_ != control.getNumDampers())
    throw std::invalid_argument("the control and the model have different dampers");
  // SampledControl has put the sample time on the output grid.
  steps_per_sample_ = std::lround(control.getSampleTime() / output_interval_s) * substeps;
  if (steps_per_sample_ < 1) throw std::invalid_argument("the sample time is below the step");

  // The Hermite hold of u_F follows I' = (I_R - I) / tau: a lag faster than the step is not
  // resolved (the exponential of I is exact, but u_F' then jumps within the step).
  std::vector<double> tau;
  for (int j = 0; j < n_d_; ++j) {
    tau.push_back(control.getTimeConstant(j));
    if (tau.back() < step_s) {
      std::ostringstream what;
      what << "the current's time constant " << tau.back() << " s is shorter than the state-space "
           << "engine's step " << step_s << " s: use more --substeps, a larger --tau or "
           << "--engine simbody";
      throw ControllerSetupError(what.str());
    }
  }
  const ControlledStateMatrices c = calcControlledStateMatrices(plant, tau);
  const int n = n_v_ + n_d_, m = static_cast<int>(c.b_c.cols()), d = n_d_;
  Eigen::MatrixXd b(n, m + 2 * d);
  b << c.b_c, c.b_i, c.b_f;
  const Discretisation disc = discretise(c.a, b, step_s);
  const Eigen::MatrixXd hermite_f = calcHermiteInputMap(disc, d, m + d);
  step_map_.resize(n, n + 4 * m + 3 * d);
  step_map_ << disc.phi, calcHermiteInputMap(disc, m), disc.g[0].middleCols(m, d),
      hermite_f.leftCols(2 * d);
  g_next_ = hermite_f.rightCols(2 * d);

  // Damper kinematics over s = {v; I} and u = {x_C'; x_C; ...}: dL = Lambda x, dL' = Lambda x',
  // the ends' rates J x', with x = {x_C; x_F}; dL'' = Lambda x'' with x_F'' from the A, B and
  // B_F rows and x_C'' = (h x_C'') / h.
  const int n_f = plant.layout->getNumFree();  // v = {x_F'; x_F; y}
  measure_ = Eigen::MatrixXd::Zero(4 * d, n + m);
  Eigen::MatrixXd acc_state = Eigen::MatrixXd::Zero(d, n);
  Eigen::MatrixXd acc_input = Eigen::MatrixXd::Zero(d, 2 * m);
  Eigen::MatrixXd acc_force = Eigen::MatrixXd::Zero(d, d);
  for (int j = 0; j < d; ++j) {
    const Eigen::RowVectorXd lambda = plant.elongation.row(j);
    const Eigen::RowVectorXd rows[4] = {lambda, lambda, plant.upper.row(j), plant.lower.row(j)};
    for (int r = 0; r < 4; ++r) {
      const bool position = r == 0;
      measure_.row(4 * j + r).segment(position ? n_f : 0, n_f) = rows[r].tail(n_f);
      measure_.row(4 * j + r).segment(n + (position ? n_c_ : 0), n_c_) = rows[r].head(n_c_);
    }
    const Eigen::RowVectorXd lambda_f = lambda.tail(n_f);
    acc_state.row(j).head(n_v_) = lambda_f * plant.a.topRows(n_f);
    acc_input.row(j).head(m) = lambda_f * plant.b.topRows(n_f);
    acc_input.row(j).segment(m, n_c_) = lambda.head(n_c_) / step_s;
    acc_force.row(j) = lambda_f * plant.b_f.topRows(n_f);
  }
  kin_state_.resize(2 * d, n);
  kin_input_ = Eigen::MatrixXd::Zero(2 * d, 2 * m);
  kin_force_ = Eigen::MatrixXd::Zero(2 * d, d);
  for (int j = 0; j < d; ++j) {
    kin_state_.row(j) = measure_.row(4 * j + 1).head(n);
    kin_input_.row(j).head(m) = measure_.row(4 * j + 1).tail(m);
  }
  kin_state_.bottomRows(d) = acc_state;
  kin_input_.bottomRows(d) = acc_input;
  kin_force_.bottomRows(d) = acc_force;
  kin_next_ = kin_state_ * g_next_;
  kin_next_.leftCols(d) += kin_force_;
}

void ControlledStateSpaceSimulator::simulate(const TrackExcitation& track,
                                             const SimulationOptions& options,
                                             SampledControl& control, TimeHistory& history) const {
  if (std::abs(options.output_interval_s - output_interval_s_) > 1e-12 * output_interval_s_)
    throw std::invalid_argument("the state-space engine records at the interval it was built for");
  const VehicleLayout& layout = *plant_.layout;
  const Eigen::MatrixXd& output_map = plant_.outputs;
  const std::vector<Channel>& channels = layout.getChannels();
  history.names = layout.getChannelNames();
  const int n = n_v_ + n_d_, m = n_u_, d = n_d_, n_f = layout.getNumFree();
  const long records = std::lround(options.duration_s / output_interval_s_);
  history.columns.resize(channels.size());
  for (std::vector<double>& column : history.columns) column.resize(records + 1);

  // p as step_map_ takes it; q = [v; u_C; h u_C'; u_F] for the outputs. Everything is allocated
  // here, nothing in the loop.
  const int uf = n + 4 * m + d;  // u_F,k in p, then h u_F,k'
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n + 4 * m + 3 * d), q(n_v_ + 2 * m + d);
  Eigen::VectorXd base(n), next(2 * d), residual(2 * d), kin(2 * d), kin0(2 * d);
  Eigen::VectorXd sample(output_map.rows()), kinematics(4 * d), su(n + m);
  SmallLu lu(2 * d);
  std::vector<double> x(n_c_ + n_f), rates(n_c_ + n_f);  // the layout's x = {x_C; x_F}, x'
  std::vector<DamperKinematics> dampers(d);
  const double h = step_s_, kpc = control.getKpc();
  std::vector<double> inverse_tau(d);
  for (int j = 0; j < d; ++j) inverse_tau[j] = 1.0 / control.getTimeConstant(j);

  // The controller at the current end of the step: measure, sample, hold I_R in p.
  const auto runController = [&](double t) {
    for (int k = 0; k < n_c_; ++k) rates[k] = p(n + k), x[k] = p(n + n_c_ + k);  // from u
    for (int k = 0; k < n_f; ++k) {
      x[n_c_ + k] = p(n_f + k);
      rates[n_c_ + k] = p(k);
    }
    su << p.head(n), p.segment(n, m);
    kinematics.noalias() = measure_ * su;
    for (int j = 0; j < d; ++j)
      dampers[j] = {kinematics(4 * j), kinematics(4 * j + 1), kinematics(4 * j + 2),
                    kinematics(4 * j + 3)};
    control.sample(t, x, rates, dampers);
    for (int j = 0; j < d; ++j) p(n + 4 * m + j) = control.getRequiredCurrents()[j];
  };
  // The damper equations at a step end with the kinematics `kin` and currents `current`: the
  // residuals of x = [u_F; h u_F'] (u_F' = du_F/dL' dL'' + du_F/dI I', I' with the I_R held in p)
  // and, on request, their Jacobian (the slope's own derivative left out).
  const auto calcResidual = [&](const Eigen::VectorXd& x, const double* current, bool jacobian) {
    for (int j = 0; j < d; ++j) {
      const DamperForce f =
          calcDamperForceAndDerivatives(control.getCurve(j), kpc, current[j], kin(j));
      const double i_rate = (p(n + 4 * m + j) - current[j]) * inverse_tau[j];
      residual(j) = x(j) - f.force_N;
      residual(d + j) =
          x(d + j) - h * (f.per_rate_N_s_per_m * kin(d + j) + f.per_current_N * i_rate);
      if (!jacobian) continue;
      for (int i = 0; i < 2 * d; ++i) {
        lu.at(j, i) = -f.per_rate_N_s_per_m * kin_next_(j, i);
        lu.at(d + j, i) = -h * f.per_rate_N_s_per_m * kin_next_(d + j, i);
      }
      lu.at(j, j) += 1.0;
      lu.at(d + j, d + j) += 1.0;
    }
  };
  // u_F and h u_F' at the step end held in p's first part, into p's u_F part: explicit, since dL''
  // depends on u_F but not on u_F'.
  const auto setForceAtStart = [&]() {
    const double* current = p.data() + n_v_;
    kin.noalias() = kin_state_ * p.head(n) + kin_input_ * p.segment(n, 2 * m);
    for (int j = 0; j < d; ++j)
      p(uf + j) = calcDamperForce(control.getCurve(j), kpc, current[j], kin(j));
    kin.noalias() += kin_force_ * p.segment(uf, d);
    next.head(d) = p.segment(uf, d);
    next.tail(d).setZero();
    calcResidual(next, current, false);
    p.segment(uf + d, d) = -residual.tail(d);
  };
  const auto record = [&](long k) {
    q.head(n_v_) = p.head(n_v_);
    q.segment(n_v_, 2 * m) = p.segment(n, 2 * m);
    q.tail(d) = p.segment(uf, d);
    sample.noalias() = output_map * q;
    history.columns[0][k] = k * output_interval_s_;
    for (size_t c = 1; c < channels.size(); ++c) {
      const int j = channels[c].index;
      double value = sample(c - 1);
      if (channels[c].kind == ChannelKind::kDamperRequiredForce)
        value = control.getRequiredForces()[j];
      else if (channels[c].kind == ChannelKind::kDamperRequiredCurrent)
        value = control.getRequiredCurrents()[j];
      else if (channels[c].kind == ChannelKind::kDamperCurrent)
        value = p(n_v_ + j);
      history.columns[c][k] = value;
    }
  };

  calcTrackInput(layout, track, 0.0, h, p.segment(n, m), p.segment(n + m, m));
  runController(0.0);
  setForceAtStart();
  record(0);
  const long steps = records * substeps_;
  bool refresh_jacobian = true;
  RunClock clock(options);
  for (long k = 1; k <= steps; ++k) {
    const double t = k * h;
    calcTrackInput(layout, track, t, h, p.segment(n + 2 * m, m), p.segment(n + 3 * m, m));
    base.noalias() = step_map_ * p;
    kin0.noalias() = kin_state_ * base + kin_input_ * p.segment(n + 2 * m, 2 * m);
    const double* current = base.data() + n_v_;  // the forces do not move the currents
    // Newton from the values at k. The Jacobian changes little from step to step: it is kept
    // (a chord iteration) and refreshed after each sample and whenever convergence is slow.
    next = p.segment(uf, 2 * d);
    bool converged = false;
    for (int iteration = 0; iteration < 40 && !converged; ++iteration) {
      const bool update = refresh_jacobian || iteration == 4;
      kin.noalias() = kin0 + kin_next_ * next;
      calcResidual(next, current, update);
      if (update) lu.factor(), refresh_jacobian = false;
      lu.solve(residual);
      next -= residual;
      const double scale = std::max(1.0, next.lpNorm<Eigen::Infinity>());
      converged = residual.lpNorm<Eigen::Infinity>() <= 1e-10 * scale;
      ++newton_iterations_;
    }
    if (!base.allFinite() || !next.allFinite()) {  // what went non-finite, looked at only now
      std::ostringstream what;
      what << "the run went non-finite at t = " << t << " s: ";
      if (!p.segment(n + 2 * m, 2 * m).allFinite())
        what << "the track input to the wheelsets is not finite; check the track";
      else
        what << "the state or the damper forces are not finite; check the model's parameters "
                "and the controller's output, or try the other engine";
      throw SimulationError(what.str());
    }
    if (!converged) {
      std::ostringstream what;
      what << "the state-space engine's damper forces did not converge at t = " << t
           << " s (the damper's slope K_PC dF/dv is too steep for the step: try more "
              "--substeps or a smaller --kpc)";
      throw SimulationError(what.str());
    }
    p.head(n).noalias() = base + g_next_ * next;
    p.segment(n, 2 * m) = p.segment(n + 2 * m, 2 * m);
    p.segment(uf, 2 * d) = next;
    // A record at a sample time shows the u_R and I_R held up to it, as the Simbody engine's.
    if (k % substeps_ == 0) record(k / substeps_), clock.reached(t);
    if (k % steps_per_sample_ == 0) {
      runController(t);
      setForceAtStart();  // the new I_R changes I', hence u_F', from here on
      refresh_jacobian = true;
    }
  }
}

}  // namespace railsim
