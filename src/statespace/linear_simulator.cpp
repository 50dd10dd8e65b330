#include "statespace/linear_simulator.h"

#include <cmath>
#include <stdexcept>

#include "statespace/discretisation.h"

namespace railsim {
namespace {

Eigen::RowVectorXd toRow(const std::vector<double>& row) {
  return Eigen::Map<const Eigen::RowVectorXd>(row.data(), static_cast<Eigen::Index>(row.size()));
}

// The index of `body` among the layout's wheelsets.
int findWheelset(const VehicleLayout& layout, int body) {
  const std::vector<int>& w = layout.getWheelsets();
  for (size_t i = 0; i < w.size(); ++i)
    if (w[i] == body) return static_cast<int>(i);
  throw std::logic_error("a constrained coordinate off the wheelsets");
}

// The element's vertical component that carries its force (its pair's mean), or null.
const LinearComponent* findVerticalComponent(const VehicleLayout& layout, int element) {
  for (const LinearComponent& c : layout.getComponents())
    if (c.element == element && c.direction == LinearComponent::Direction::kVertical &&
        !c.antisymmetric)
      return &c;
  return nullptr;
}

}  // namespace

void calcTrackInput(const VehicleLayout& layout, const TrackExcitation& track, double t, double h,
                    Eigen::Ref<Eigen::VectorXd> u, Eigen::Ref<Eigen::VectorXd> h_udot) {
  const int n_c = layout.getNumConstrained();
  const int n_a = static_cast<int>(u.size()) - 2 * n_c;
  for (int k = 0; k < n_c; ++k) {
    const Coordinate& c = layout.getConstrainedCoordinates()[k];
    const WheelsetExcitation* profile =
        c.kind == Coordinate::Kind::kWheelsetBounce ? track.vertical : track.cross_level;
    const WheelsetMotion m =
        profile ? profile->calcMotion(findWheelset(layout, c.body), t) : WheelsetMotion{};
    u(k) = m.zdot_m_s, u(n_c + k) = m.z_m;
    h_udot(k) = h * m.zddot_m_s2, h_udot(n_c + k) = h * m.zdot_m_s;
  }
  for (int i = 0; i < n_a; ++i) {
    const WheelsetMotion a = track.alignment ? track.alignment->calcMotion(i, t) : WheelsetMotion{};
    u(2 * n_c + i) = a.z_m, h_udot(2 * n_c + i) = h * a.zdot_m_s;
  }
}

Eigen::MatrixXd calcLinearOutputMap(const LinearModel& model, double speed_m_s, double step_s) {
  const VehicleLayout& layout = model.getLayout();
  const int n_c = layout.getNumConstrained(), n_f = model.getNumFree();
  const int n_d = static_cast<int>(layout.getSemiActiveDampers().size());
  const int n_v = model.getNumStates(), n_u = model.getNumInputs(), uf = n_v + 2 * n_u;
  const int n_q = uf + n_d;
  const Eigen::MatrixXd a = model.calcA(speed_m_s), b = model.calcB(speed_m_s);
  // x = {x_C; x_F}, its rate and its acceleration over q = [v; u; h u'].
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n_c + n_f, n_q);
  Eigen::MatrixXd xdot = x, xddot = x;
  x.topRows(n_c).middleCols(n_v + n_c, n_c).setIdentity();
  x.bottomRows(n_f).middleCols(n_f, n_f).setIdentity();
  xdot.topRows(n_c).middleCols(n_v, n_c).setIdentity();
  xdot.bottomRows(n_f).leftCols(n_f).setIdentity();
  xddot.topRows(n_c).middleCols(n_v + n_u, n_c).setIdentity() /= step_s;
  xddot.bottomRows(n_f).leftCols(n_v) = a.topRows(n_f);
  xddot.bottomRows(n_f).middleCols(n_v, n_u) = b.topRows(n_f);
  if (n_d > 0) xddot.bottomRows(n_f).rightCols(n_d) = model.calcBF().topRows(n_f);
  std::vector<const LinearComponent*> damper_component(n_d, nullptr);
  for (const LinearComponent& c : layout.getComponents())
    if (c.damper >= 0) damper_component[c.damper] = &c;

  const std::vector<Channel>& channels = layout.getChannels();
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(channels.size()) - 1, n_q);
  for (size_t ch = 1; ch < channels.size(); ++ch) {
    const int i = channels[ch].index;
    const Eigen::Index row = static_cast<Eigen::Index>(ch) - 1;
    switch (channels[ch].kind) {
      case ChannelKind::kTime:
        break;
      case ChannelKind::kWheelsetInput:
        map.row(row) = x.row(i);
        break;
      case ChannelKind::kCoordinate:
        map.row(row) = x.row(n_c + i);
        break;
      case ChannelKind::kCoordinateAcceleration:
        map.row(row) = xddot.row(n_c + i);
        break;
      case ChannelKind::kSupportPosition:
      case ChannelKind::kSupportAcceleration: {
        const SupportPoint& p = layout.getSupportPoints()[i];
        const Eigen::RowVectorXd z = toRow(layout.getEnd(p.element, p.upper).jacobian[2]);
        map.row(row) = z * (channels[ch].kind == ChannelKind::kSupportPosition ? x : xddot);
        break;
      }
      case ChannelKind::kElementForce:
      case ChannelKind::kElementDamperForce: {
        // -k dL - c dL' (an air spring: -k dL - k_U (dL - y)) along the mean vertical row.
        const LinearComponent* c = findVerticalComponent(layout, i);
        if (c == nullptr) break;
        const Eigen::RowVectorXd dl = toRow(c->row);
        map.row(row) = -c->damping * dl * xdot;
        if (channels[ch].kind == ChannelKind::kElementDamperForce) break;
        map.row(row) -= c->stiffness * dl * x;
        if (c->damper >= 0) map(row, uf + c->damper) += 1.0;  // the semi-active damper's u_F
        if (c->internal_state >= 0) {
          const InternalState& s = layout.getInternalStates()[c->internal_state];
          map.row(row) -= s.upper_stiffness * dl * x;
          map(row, 2 * n_f + c->internal_state) += s.upper_stiffness;
        }
        break;
      }
      case ChannelKind::kWheelsetAlignment:
        map(row, n_v + 2 * n_c + i) = 1.0;
        break;
      case ChannelKind::kDamperForce:
        map(row, uf + i) = 1.0;
        break;
      case ChannelKind::kDamperElongationRate:
        if (damper_component[i] == nullptr)  // VehicleLayout refuses a damper with no motion
          throw std::logic_error("a semi-active damper without a component: " + channels[ch].name);
        map.row(row) = toRow(damper_component[i]->row) * xdot;
        break;
      case ChannelKind::kDamperRequiredForce:
      case ChannelKind::kDamperRequiredCurrent:
      case ChannelKind::kDamperCurrent:
        break;  // filled by the controlled engine
    }
  }
  return map;
}

LinearSimulator::LinearSimulator(const LinearModel& model, double speed_m_s, double step_s)
    : model_(model), speed_m_s_(speed_m_s), step_s_(step_s) {
  if (model.getLayout().isSemiActive())
    throw std::invalid_argument(
        "the linear simulator runs passive layouts (a controlled run: "
        "ControlledStateSpaceSimulator)");
  outputs_ = calcLinearOutputMap(model, speed_m_s, step_s);
  const Discretisation d = discretise(model.calcA(speed_m_s), model.calcB(speed_m_s), step_s);
  phi_ = d.phi;
  gamma_ = calcHermiteInputMap(d, model.getNumInputs());
}

TimeHistory LinearSimulator::simulate(const TrackExcitation& track,
                                      const SimulationOptions& options) const {
  const VehicleLayout& layout = model_.getLayout();
  checkSimulationOptions(options, layout.getChannels().size());
  const double h = step_s_;
  if (std::abs(options.output_interval_s - h) > 1e-12 * h || track.speed_m_s != speed_m_s_)
    throw std::invalid_argument("the linear simulator runs at its own step and speed");
  const int m = model_.getNumInputs(), n_v = model_.getNumStates();

  TimeHistory history;
  history.names = layout.getChannelNames();
  history.columns.assign(history.names.size(), {});
  const long samples = std::lround(options.duration_s / h);
  for (std::vector<double>& column : history.columns) column.reserve(samples + 1);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n_v), next(n_v);
  Eigen::VectorXd w(4 * m);  // [u_k; h u_k'; u_k+1; h u_k+1']
  calcTrackInput(layout, track, 0.0, h, w.segment(0, m), w.segment(m, m));
  Eigen::VectorXd q(n_v + 2 * m), values(outputs_.rows());
  std::vector<double> row(history.names.size());
  RunClock clock(options);
  for (long k = 0; k <= samples; ++k) {
    const double t = k * h;
    clock.reached(t);
    q.head(n_v) = v;
    q.tail(2 * m) = w.head(2 * m);
    values.noalias() = outputs_ * q;
    row[0] = t;
    for (Eigen::Index c = 0; c < values.size(); ++c) row[1 + c] = values(c);
    history.appendSample(row);
    if (k == samples) break;
    calcTrackInput(layout, track, t + h, h, w.segment(2 * m, m), w.segment(3 * m, m));
    next.noalias() = phi_ * v;
    next.noalias() += gamma_ * w;
    v.swap(next);
    w.head(2 * m) = w.tail(2 * m);
  }
  requireFiniteHistory(history);
  return history;
}

}  // namespace railsim
